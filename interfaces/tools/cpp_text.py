"""Helpers that turn Python values into C++ and YAML source text."""

import json


def cpp_string(text):
    """A C++ narrow string literal holding text encoded as UTF-8."""
    out = ['"']
    for byte in text.encode('utf-8'):
        char = chr(byte)
        if char in '"\\':
            out.append('\\' + char)
        elif 0x20 <= byte < 0x7f:
            out.append(char)
        else:
            out.append(f'\\{byte:03o}')
    out.append('"')
    return ''.join(out)


def literal_text(value):
    """The text the registry stores for a default or constant value."""
    if value is None:
        return ''
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, float):
        return repr(value)
    return str(value)


def yaml_flow(value):
    """A YAML flow text for a sample value tree (dicts, lists and scalars)."""
    if isinstance(value, dict):
        return '{' + ', '.join(f'{k}: {yaml_flow(v)}' for k, v in value.items()) + '}'
    if isinstance(value, list):
        return '[' + ', '.join(yaml_flow(v) for v in value) + ']'
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, float):
        return repr(value)
    return str(value)
