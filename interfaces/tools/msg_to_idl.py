#!/usr/bin/python3
"""Convert the .msg, .srv and .action files of the interfaces folder to .idl.

The conversion is done by Debian's rosidl_adapter, exactly as ROS 2 does it.
With --output-dir the .idl files go to <output-dir>/<pkg>/<msg|srv|action>/;
without it they are written beside their .msg, .srv or .action file, which is how the committed
.idl files are produced.
"""

import argparse
import pathlib
import sys

from rosidl_adapter.action import convert_action_to_idl
from rosidl_adapter.msg import convert_msg_to_idl
from rosidl_adapter.srv import convert_srv_to_idl


def interface_files(root):
    """Yield (package_dir, relative_file) for every .msg, .srv and .action below root."""
    found = sorted(root.glob('*/msg/*.msg')) + sorted(root.glob('*/srv/*.srv'))
    for path in found + sorted(root.glob('*/action/*.action')):
        package_dir = path.parent.parent
        yield package_dir, path.relative_to(package_dir)


def convert(package_dir, relative_file, output_dir):
    """Convert one file and return the path of the .idl written.

    rosidl_adapter prints a line per file read and written; empy, which it uses,
    needs the real stdout, so those lines are not suppressed.
    """
    output_dir.mkdir(parents=True, exist_ok=True)
    function = {'.msg': convert_msg_to_idl, '.srv': convert_srv_to_idl,
                '.action': convert_action_to_idl}[relative_file.suffix]
    return function(package_dir, package_dir.name, relative_file, output_dir)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--root', required=True, help='the interfaces folder')
    parser.add_argument('--output-dir', help='where to write instead of beside the sources')
    args = parser.parse_args(argv)
    root = pathlib.Path(args.root).resolve()
    for package_dir, relative_file in interface_files(root):
        if args.output_dir:
            out = pathlib.Path(args.output_dir).resolve() / package_dir.name / relative_file.parent
        else:
            out = package_dir / relative_file.parent
        convert(package_dir, relative_file, out)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
