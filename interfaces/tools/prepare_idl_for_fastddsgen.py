#!/usr/bin/python3
"""Write a copy of one rosidl .idl file that fastddsgen 2.3.0 can read.

The committed .idl files are exactly what rosidl_adapter produces. fastddsgen
2.3.0 cannot read all of them as they are, for three reasons:

* rosidl .idl files have no include guards, so a type included along two paths
  (Path includes Header, and PoseStamped which includes Header again) is
  defined twice and rejected. The copy gets an include guard.
* The same array typedef (typedef double double__36[36]) appears in two files
  of one module (PoseWithCovariance and TwistWithCovariance). Each typedef gets
  its own guard.
* Escaped quotes inside @verbatim comment texts are not understood. The
  @verbatim annotations are dropped: they only carry comments.

An action's .idl (pkg/action/Name.idl) holds only Name_Goal, Name_Result and
Name_Feedback; rosidl derives the structs that travel on the wire from them.
The copy gets those too, as rosidl_parser's Action defines them:
Name_SendGoal_Request {goal_id, goal}, Name_SendGoal_Response {accepted,
stamp}, Name_GetResult_Request {goal_id}, Name_GetResult_Response {status,
result} and Name_FeedbackMessage {goal_id, feedback}, with the includes of
unique_identifier_msgs/msg/UUID.idl and builtin_interfaces/msg/Time.idl.

Usage: prepare_idl_for_fastddsgen.py <source.idl> <destination.idl> <pkg/subfolder/Name.idl>
"""

import pathlib
import re
import sys

ENCODING = 'iso-8859-1'  # The encoding rosidl_adapter writes.


def strip_verbatim(text):
    """Remove every @verbatim (...) annotation and the whitespace after it."""
    out, index = [], 0
    while True:
        start = text.find('@verbatim (', index)
        if start < 0:
            out.append(text[index:])
            return ''.join(out)
        out.append(text[index:start])
        position, depth, in_string = start + len('@verbatim ('), 1, False
        while depth:
            char = text[position]
            if in_string:
                if char == '\\':
                    position += 1
                elif char == '"':
                    in_string = False
            elif char == '"':
                in_string = True
            elif char == '(':
                depth += 1
            elif char == ')':
                depth -= 1
            position += 1
        trailing = re.match(r'[ \t]*\n[ \t]*', text[position:])
        index = position + (trailing.end() if trailing else 0)


def guard_typedefs(text, module):
    """Wrap each array typedef in a guard named after its module and name."""
    def wrap(match):
        guard = f'VEER_IDL_TYPEDEF_{module}_{match.group(1)}'.upper()
        return f'#ifndef {guard}\n#define {guard}\n{match.group(0)}\n#endif'
    return re.sub(r'^[ \t]*typedef [^;]* (\w+)\[\d+\];$', wrap, text, flags=re.M)


# The includes rosidl_parser's Action adds for the structs it derives.
ACTION_IMPLICIT_INCLUDES = ['builtin_interfaces/msg/Time.idl', 'unique_identifier_msgs/msg/UUID.idl']


def action_derived_structs(package, name):
    """The IDL of the structs rosidl derives from action pkg/action/name."""
    own = f'{package}::action::{name}'
    uuid = 'unique_identifier_msgs::msg::UUID'
    return (f'    struct {name}_SendGoal_Request {{\n'
            f'      {uuid} goal_id;\n      {own}_Goal goal;\n    }};\n'
            f'    struct {name}_SendGoal_Response {{\n'
            f'      boolean accepted;\n      builtin_interfaces::msg::Time stamp;\n    }};\n'
            f'    struct {name}_GetResult_Request {{\n      {uuid} goal_id;\n    }};\n'
            f'    struct {name}_GetResult_Response {{\n'
            f'      int8 status;\n      {own}_Result result;\n    }};\n'
            f'    struct {name}_FeedbackMessage {{\n'
            f'      {uuid} goal_id;\n      {own}_Feedback feedback;\n    }};\n')


def add_action_structs(text, package, name):
    """Insert the derived structs at the end of the action module, and their includes."""
    end = re.search(r'\n  \};\n\};\s*$', text)
    if end is None:
        raise ValueError(f'{package}/action/{name}.idl: no closing of module {package}::action')
    text = text[:end.start() + 1] + action_derived_structs(package, name) + text[end.start() + 1:]
    includes = ''.join(f'#include "{i}"\n' for i in ACTION_IMPLICIT_INCLUDES
                       if f'#include "{i}"' not in text)
    return includes + text


def prepare(text, relative):
    """Return the fastddsgen-ready text of a file at relative path pkg/subfolder/Name.idl."""
    package, subfolder = relative.parts[0], relative.parts[1]
    if subfolder == 'action':
        text = add_action_structs(text, package, relative.stem)
    text = guard_typedefs(strip_verbatim(text), f'{package}_{subfolder}')
    guard = 'VEER_IDL_' + re.sub(r'\W', '_', relative.with_suffix('').as_posix()).upper()
    return f'#ifndef {guard}\n#define {guard}\n{text}#endif  // {guard}\n'


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    source, destination, relative = pathlib.Path(argv[0]), pathlib.Path(argv[1]), argv[2]
    text = prepare(source.read_text(encoding=ENCODING), pathlib.PurePosixPath(relative))
    destination.parent.mkdir(parents=True, exist_ok=True)
    destination.write_text(text, encoding=ENCODING)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
