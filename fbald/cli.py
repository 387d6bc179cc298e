"""Command line entry point: ``fbald <command>``."""
import argparse
import sys


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fbald", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("version", help="print the fbald version")
    args = parser.parse_args(argv)
    if args.command == "version":
        from importlib.metadata import version
        print(version("fbald"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
