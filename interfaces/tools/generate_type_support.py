#!/usr/bin/python3
"""Generate the C++ type support of veer_interfaces from the .idl files.

Run with an interpreter that can import rosidl_parser (Debian's /usr/bin/python3).
It writes, below --output-dir:

  include/<pkg>/<msg|srv|action>/<snake_name>.hpp  traits binding each fastddsgen type
  src/type_registry_data.cpp                the introspection table and type hashes
  test/all_types_test.cpp                   per-type GoogleTest checks

With --print-outputs it only prints the relative paths it would write, one a
line, for CMake.
"""

import argparse
import pathlib
import sys

# Keep the source tree clean: no __pycache__ next to the tools.
sys.dont_write_bytecode = True
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import emit_headers  # noqa: E402
import emit_registry  # noqa: E402
import emit_tests  # noqa: E402
import type_hash  # noqa: E402
import type_model  # noqa: E402


def outputs(root):
    """Return {relative path: text} of every generated file."""
    types, services, actions = type_model.load_all(root)
    hashes = {name: type_hash.type_hash(info, types) for name, info in types.items()}
    files = {}
    for path, text in emit_headers.interface_headers(types, services, hashes, actions):
        files[f'include/{path}'] = text
    files['src/type_registry_data.cpp'] = emit_registry.registry_text(types, hashes)
    headers = [p[len('include/'):] for p in files if p.startswith('include/')]
    files['test/all_types_test.cpp'] = emit_tests.tests_text(types, headers)
    return files


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding='utf-8')


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--idl-root', required=True, help='folder holding <pkg>/<msg|srv|action>/*.idl')
    parser.add_argument('--output-dir', help='folder to write the generated files into')
    parser.add_argument('--print-outputs', action='store_true',
                        help='print the relative paths of the generated files and stop')
    args = parser.parse_args(argv)
    files = outputs(pathlib.Path(args.idl_root))
    if args.print_outputs:
        print('\n'.join(sorted(files)))
        return 0
    if not args.output_dir:
        parser.error('--output-dir is required unless --print-outputs is given')
    out = pathlib.Path(args.output_dir)
    for relative, text in files.items():
        write(out / relative, text)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
