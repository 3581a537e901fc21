"""noc's in-tree PEP 517 build backend (pyproject.toml: backend-path): the Python package noc
as a wheel, built by CMake with the tools on the machine and nothing downloaded.

The package is what CMake lays out in <build>/python/noc/ (src/noc/python/CMakeLists.txt): the
extension noc._noc, noc/__init__.py, noc/__main__.py and the type stubs. Where the build is:
  - a build folder already configured with the module (NOC_BUILD_PYTHON on, static libraries,
    for this Python): NOC_PYTHON_BUILD_DIR=<folder> in the environment or
    `--config-settings build-dir=<folder>`. Only the module target is brought up to date there
    (nothing when it is), so a wheel of a built tree takes seconds.
  - otherwise a temporary folder: the library and the module configured and built from scratch
    (Release, no tests or benchmarks), then removed. CMAKE_ARGS adds configure arguments and
    CMAKE_BUILD_PARALLEL_LEVEL sets the jobs (default: every core).
"""
import base64
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import tempfile
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE_FILES = ["__init__.py", "__main__.py", "_noc.pyi", "py.typed"]


def _project():
    try:
        import tomllib
    except ImportError as e:  # Python < 3.11
        raise RuntimeError("noc's build backend needs Python 3.11 or later (tomllib)") from e
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as f:
        return tomllib.load(f)["project"]


def _version():
    """The version CMakeLists.txt's project() gives (noc --version, noc.__version__)."""
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(noc VERSION (\d+\.\d+\.\d+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(noc VERSION x.y.z)")
    return m.group(1)


def _tag():
    """cpXY-cpXY-<platform>: the extension is for this interpreter and machine."""
    if sys.implementation.name != "cpython":
        raise RuntimeError("noc's module is built for CPython, not " + sys.implementation.name)
    soabi = sysconfig.get_config_var("SOABI") or ""
    m = re.match(r"cpython-(\d+)([a-z]*)", soabi)
    if not m:
        raise RuntimeError("cannot tell this Python's ABI from SOABI '%s'" % soabi)
    py = "cp%d%d" % sys.version_info[:2]
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return "%s-cp%s%s-%s" % (py, m.group(1), m.group(2), platform)


def _dist_info_name():
    return "noc-%s.dist-info" % _version()


def _metadata():
    p = _project()
    lines = ["Metadata-Version: 2.1", "Name: " + p["name"], "Version: " + _version(),
             "Summary: " + p["description"], "License: MIT",
             "Requires-Python: " + p["requires-python"]]
    lines += ["Requires-Dist: " + d for d in p.get("dependencies", [])]
    lines += ["Description-Content-Type: text/markdown", ""]
    with open(os.path.join(ROOT, p["readme"]), encoding="utf-8") as f:
        return "\n".join(lines) + "\n" + f.read()


def _wheel_file():
    return ("Wheel-Version: 1.0\nGenerator: noc_backend\nRoot-Is-Purelib: false\nTag: %s\n"
            % _tag())


def _write_dist_info(folder):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "METADATA"), "w", encoding="utf-8") as f:
        f.write(_metadata())
    with open(os.path.join(folder, "WHEEL"), "w", encoding="utf-8") as f:
        f.write(_wheel_file())
    shutil.copyfile(os.path.join(ROOT, "LICENSE"), os.path.join(folder, "LICENSE"))


def _run(args):
    print("noc_backend: " + " ".join(shlex.quote(a) for a in args), flush=True)
    subprocess.run(args, check=True)


def _cache_value(build, key):
    with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8", errors="replace") as f:
        for line in f:
            m = re.match(r"%s:[A-Z]+=(.*)$" % re.escape(key), line.rstrip("\n"))
            if m:
                return m.group(1)
    return None


def _jobs():
    return os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)


def _build_module(build):
    _run(["cmake", "--build", build, "--target", "noc_python", "--parallel", _jobs()])


def _check_existing(build):
    if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
        raise RuntimeError("%s is not a configured CMake build folder (no CMakeCache.txt)" % build)
    if (_cache_value(build, "NOC_BUILD_PYTHON") or "").upper() not in ("ON", "TRUE", "1", "YES"):
        raise RuntimeError("%s was configured without the Python module: -DNOC_BUILD_PYTHON=ON"
                           % build)
    if (_cache_value(build, "BUILD_SHARED_LIBS") or "").upper() in ("ON", "TRUE", "1", "YES"):
        raise RuntimeError("%s is a shared build: its module needs the build's libraries; give a "
                           "static build (the default) or none" % build)


def _package_folder(build):
    folder = os.path.join(build, "python", "noc")
    extension = "_noc" + sysconfig.get_config_var("EXT_SUFFIX")
    if not os.path.isfile(os.path.join(folder, extension)):
        raise RuntimeError("%s holds no %s: the build's module is for another Python (%s); "
                           "configure it with -DPYTHON_EXECUTABLE=%s" % (
                               folder, extension, _cache_value(build, "PYTHON_EXECUTABLE"),
                               sys.executable))
    return folder, [extension] + PACKAGE_FILES


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (name, digest, len(data))


def _write_wheel(wheel_directory, folder, names):
    dist_info = _dist_info_name()
    wheel_name = "noc-%s-%s.whl" % (_version(), _tag())
    entries = []
    for name in names:
        with open(os.path.join(folder, name), "rb") as f:
            entries.append(("noc/" + name, f.read()))
    with tempfile.TemporaryDirectory() as tmp:
        _write_dist_info(os.path.join(tmp, dist_info))
        for name in ("METADATA", "WHEEL", "LICENSE"):
            with open(os.path.join(tmp, dist_info, name), "rb") as f:
                entries.append((dist_info + "/" + name, f.read()))
    record = dist_info + "/RECORD"
    lines = [_record_line(n, d) for n, d in entries] + [record + ",,"]
    entries.append((record, ("\n".join(lines) + "\n").encode()))
    path = os.path.join(wheel_directory, wheel_name)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if name.endswith(".so") else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    return wheel_name


def _existing_build(config_settings):
    build = (config_settings or {}).get("build-dir") or os.environ.get("NOC_PYTHON_BUILD_DIR")
    return os.path.abspath(os.path.join(ROOT, build)) if build else None


# --- PEP 517 hooks ----------------------------------------------------------------------------

def get_requires_for_build_wheel(config_settings=None):
    return []  # CMake and the compilers are the machine's (tools/setup.sh)


def get_requires_for_build_sdist(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    _write_dist_info(os.path.join(metadata_directory, _dist_info_name()))
    return _dist_info_name()


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    build = _existing_build(config_settings)
    if build:
        _check_existing(build)
        _build_module(build)
        return _write_wheel(wheel_directory, *_package_folder(build))
    with tempfile.TemporaryDirectory(prefix="noc-wheel-") as build:
        _run(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
              "-DNOC_BUILD_TESTS=OFF", "-DNOC_BUILD_BENCHES=OFF", "-DNOC_BUILD_PYTHON=ON",
              "-DBUILD_SHARED_LIBS=OFF", "-DPYTHON_EXECUTABLE=" + sys.executable]
             + shlex.split(os.environ.get("CMAKE_ARGS", "")))
        _build_module(build)
        return _write_wheel(wheel_directory, *_package_folder(build))


def build_sdist(sdist_directory, config_settings=None):
    """The source tree (git's files where it is a checkout), no build folders."""
    base = "noc-%s" % _version()
    try:
        files = subprocess.run(["git", "-C", ROOT, "ls-files", "-z"], check=True,
                               capture_output=True).stdout.decode().split("\0")
        files = [f for f in files if f and os.path.isfile(os.path.join(ROOT, f))]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for folder, dirs, names in os.walk(ROOT):
            dirs[:] = [d for d in dirs if d != ".git" and not d.startswith("build")]
            files += [os.path.relpath(os.path.join(folder, n), ROOT) for n in names]
    name = base + ".tar.gz"
    with tarfile.open(os.path.join(sdist_directory, name), "w:gz") as tar:
        for f in sorted(files):
            tar.add(os.path.join(ROOT, f), arcname=base + "/" + f, recursive=False)
        with tempfile.NamedTemporaryFile("w", delete=False, encoding="utf-8") as info:
            info.write(_metadata())
        tar.add(info.name, arcname=base + "/PKG-INFO")
        os.unlink(info.name)
    return name
