"""python3 -m noc: the installed package's version and the OpenCL devices it can use.

    python3 -m noc --version     noc X.Y.Z (and where the package is)
    python3 -m noc devices       the devices noc.devices() lists, * the default one"""
import argparse
import os
import sys

import noc


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m noc", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    parser.add_argument("command", nargs="?", choices=["devices"], help="list the OpenCL devices")
    args = parser.parse_args(argv)
    if args.version:
        print("noc %s (%s)" % (noc.__version__, os.path.dirname(noc.__file__)))
        return 0
    if args.command == "devices":
        found = noc.devices()
        if not found:
            print("no OpenCL devices found")
            return 1
        for d in found:
            print("[%d]%s %s (%s, %s; %s)" % (d["index"], "*" if d["default"] else " ", d["name"],
                                               d["type"], d["version"], d["platform"]))
        return 0
    parser.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
