"""The RIHS01 type hash of ROS 2 Jazzy, computed from the type model.

This follows section 4 of docs/ros2-interop.md: the hash is the SHA-256 of
the JSON text of the type description (the type and every type it references,
sorted by name), without default values and without constants.
"""

import hashlib
import json

# Field type ids of type_description_interfaces/msg/FieldType.
BASE_TYPE_IDS = {
    'Nested': 1,
    'Int8': 2,
    'Uint8': 3,
    'Int16': 4,
    'Uint16': 5,
    'Int32': 6,
    'Uint32': 7,
    'Int64': 8,
    'Uint64': 9,
    'Float32': 10,
    'Float64': 11,
    'Char': 13,
    'Boolean': 15,
    'Octet': 16,
    'String': 17,
    'WString': 18,
}
BOUNDED_STRING_IDS = {'String': 21, 'WString': 22}
CONTAINER_OFFSETS = {'None': 0, 'Array': 48, 'BoundedSequence': 96, 'UnboundedSequence': 144}


def field_type_id(field):
    """The type id of a field: its base id plus the offset of its container."""
    if field.kind in BOUNDED_STRING_IDS and field.string_capacity > 0:
        base = BOUNDED_STRING_IDS[field.kind]
    else:
        base = BASE_TYPE_IDS[field.kind]
    return base + CONTAINER_OFFSETS[field.container]


def individual_description(info):
    """The description of one type alone, with its fields in order."""
    fields = []
    for field in info.fields:
        fields.append({
            'name': field.name,
            'type': {
                'type_id': field_type_id(field),
                'capacity': field.capacity,
                'string_capacity': field.string_capacity,
                'nested_type_name': field.nested_type,
            },
        })
    return {'type_name': info.ros_name, 'fields': fields}


def referenced_types(info, types):
    """Every type reachable from info's fields, info itself excluded."""
    found, pending = {}, [info]
    while pending:
        current = pending.pop()
        for field in current.fields:
            if field.nested_type and field.nested_type not in found:
                found[field.nested_type] = types[field.nested_type]
                pending.append(types[field.nested_type])
    found.pop(info.ros_name, None)
    return [found[name] for name in sorted(found)]


def hashed_text(info, types):
    """The exact JSON text that is hashed for a type."""
    description = {
        'type_description': individual_description(info),
        'referenced_type_descriptions': [
            individual_description(t) for t in referenced_types(info, types)],
    }
    return json.dumps(description, ensure_ascii=True, indent=None, separators=(', ', ': '),
                      sort_keys=False)


def type_hash(info, types):
    """The RIHS01 hash string of a type, e.g. RIHS01_9c45bf16...."""
    digest = hashlib.sha256(hashed_text(info, types).encode('utf-8')).hexdigest()
    return f'RIHS01_{digest}'
