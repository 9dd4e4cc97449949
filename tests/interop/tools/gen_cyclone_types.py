#!/usr/bin/python3
"""Compile veer_interfaces' .idl files with Cyclone DDS's idlc (C, no type information).

Each file is first passed through veer_interfaces' prepare_idl_for_fastddsgen.py, the step
that makes rosidl's .idl files (which have no include guards and repeat array typedefs across
files of one module) compilable one by one; it changes no type. idlc then writes
OUT/<pkg>/<msg|srv>/<Name>.c and .h. -f case-sensitive is needed for std_msgs/String and
rosgraph_msgs/Clock (a field 'clock' of a struct 'Clock'); -t leaves out the XTypes type
information, as ROS 2's rmw implementations do not send one either.

Usage: gen_cyclone_types.py --idlc IDLC --prepare PREPARE.py --idl-root ROOT --out OUT REL.idl...
"""
import argparse
import os
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--idlc', required=True)
    ap.add_argument('--prepare', required=True)
    ap.add_argument('--idl-root', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    prepared = os.path.join(a.out, '_prepared_idl')
    for rel in a.files:
        dst = os.path.join(prepared, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        subprocess.run([sys.executable, a.prepare, os.path.join(a.idl_root, rel), dst, rel],
                       check=True)
    for rel in a.files:
        r = subprocess.run([a.idlc, '-t', '-f', 'case-sensitive', '-b', prepared, '-o', a.out,
                            '-I', prepared, os.path.join(prepared, rel)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write('idlc failed on %s:\n%s%s' % (rel, r.stdout, r.stderr))
            return 1
        stem = os.path.splitext(rel)[0]
        for ext in ('.c', '.h'):
            if not os.path.exists(os.path.join(a.out, stem + ext)):
                sys.stderr.write('idlc wrote no %s%s\n' % (stem, ext))
                return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
