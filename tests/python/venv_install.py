#!/usr/bin/env python3
"""`pip install` of the repository into a fresh virtual environment, then the package used from
there alone: a venv made with --system-site-packages (Debian's NumPy and Pillow), the package
installed with pip --no-build-isolation --no-index (nothing downloaded) from an existing CMake
build folder (NOC_PYTHON_BUILD_DIR: only the module target brought up to date, the library not
rebuilt), then from another working directory, without PYTHONPATH: `python -m noc --version`,
the stubs test against the installed stubs, examples/python_bindings.py and
examples/atlas_render.py on the atlas it wrote.

    venv_install.py SOURCE BUILD WORK FONT"""
import os
import shutil
import subprocess
import sys
import time

source, build, work, font = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
venv = os.path.join(work, "venv")
python = os.path.join(venv, "bin", "python")
env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}


def run(what, args, cwd=work, extra_env=None):
    start = time.monotonic()
    r = subprocess.run(args, cwd=cwd, env=dict(env, **(extra_env or {})), capture_output=True,
                       text=True)
    print("%s: %.1f s" % (what, time.monotonic() - start), flush=True)
    if r.returncode != 0:
        sys.exit("%s failed (%d):\n%s\n%s" % (what, r.returncode, r.stdout, r.stderr))
    return r.stdout


# --without-pip: the venv runs Debian's pip, which it sees with the system's site packages
# (ensurepip would copy another into it, 5 s of the test's 12), and installs into the venv.
run("venv", [sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", venv])
run("pip install", [python, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                    "--disable-pip-version-check", "--no-input", "--no-cache-dir", source],
    extra_env={"NOC_PYTHON_BUILD_DIR": build})
site = run("site", [python, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"]).strip()

elsewhere = os.path.join(work, "elsewhere")
os.makedirs(elsewhere)
version = run("python -m noc --version", [python, "-m", "noc", "--version"], cwd=elsewhere)
expected = "(%s)" % os.path.join(site, "noc")
if not version.startswith("noc ") or expected not in version:
    sys.exit("python -m noc --version printed %r, not noc X.Y.Z %s" % (version, expected))
print(version.strip())
# The installed files: the extension, the Python part and the stubs, nothing of the build.
installed = sorted(os.listdir(os.path.join(site, "noc")))
for name in ("__init__.py", "__main__.py", "_noc.pyi", "py.typed"):
    if name not in installed:
        sys.exit("the installed package lacks %s: %s" % (name, installed))
if not any(n.startswith("_noc.") and n.endswith(".so") for n in installed):
    sys.exit("the installed package has no extension: %s" % installed)
run("the stubs test, installed", [python, os.path.join(source, "tests/python/test_stubs.py")],
    cwd=elsewhere)
out = os.path.join(work, "example")
os.makedirs(out)
print(run("examples/python_bindings.py", [python, os.path.join(source, "examples",
                                                             "python_bindings.py"),
                                          font, out, "30"], cwd=elsewhere).strip())
run("examples/atlas_render.py", [python, os.path.join(source, "examples", "atlas_render.py"),
                                 os.path.join(out, "neuro-atlas.json"), "Neuro",
                                 os.path.join(out, "atlas-line.png")], cwd=elsewhere)
for name in ("neuro.nocpack", "neuro.png", "neuro-atlas.png", "neuro-atlas.json",
             "atlas-line.png"):
    if not os.path.getsize(os.path.join(out, name)):
        sys.exit("the examples wrote no " + name)
print("installed into %s and ran from %s" % (site, elsewhere))
