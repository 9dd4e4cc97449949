"""A small model of the interface types, read from their .idl files.

The .idl files are parsed with Debian's rosidl_parser, the parser ROS 2 itself
uses. Every message, and the request and response of every service, becomes a
TypeInfo with its fields in wire order; the generators only use this model.
"""

import dataclasses
import pathlib
import re

from rosidl_parser import definition
from rosidl_parser.parser import parse_idl_file

# IDL basic type name to the FieldKind enumerator of type_registry.hpp.
BASIC_KINDS = {
    'boolean': 'Boolean',
    'octet': 'Octet',
    'uint8': 'Uint8',
    'char': 'Char',
    'int8': 'Int8',
    'int16': 'Int16',
    'uint16': 'Uint16',
    'int32': 'Int32',
    'uint32': 'Uint32',
    'int64': 'Int64',
    'uint64': 'Uint64',
    'float': 'Float32',
    'double': 'Float64',
}

# The name rosidl_adapter gives the member it adds to an empty message.
EMPTY_STRUCTURE_MEMBER = 'structure_needs_at_least_one_member'


@dataclasses.dataclass
class Field:
    """One member of a struct, in wire order."""

    name: str
    kind: str  # A FieldKind enumerator name.
    container: str  # A ContainerKind enumerator name.
    capacity: int  # Array size or sequence bound, else 0.
    string_capacity: int  # String bound, else 0.
    nested_type: str  # 'pkg/msg/Name' for a nested struct, else ''.
    default: object  # The @default value as parsed, or None.


@dataclasses.dataclass
class Constant:
    """One constant of a message, from its <Name>_Constants module."""

    name: str
    kind: str
    value: object


@dataclasses.dataclass
class TypeInfo:
    """A struct that travels on the wire: a message, a service request or response, or one of
    an action's goal, result, feedback and the messages rosidl derives from them."""

    package: str
    subfolder: str  # 'msg', 'srv' or 'action'.
    name: str  # 'Twist', or 'GetParameters_Request'.
    interface: str  # The .idl stem: 'Twist', or 'GetParameters'.
    fields: list
    constants: list

    @property
    def ros_name(self):
        return f'{self.package}/{self.subfolder}/{self.name}'

    @property
    def dds_name(self):
        return f'{self.package}::{self.subfolder}::dds_::{self.name}_'

    @property
    def cpp_name(self):
        return f'{self.package}::{self.subfolder}::{self.name}'

    @property
    def fastddsgen_header(self):
        return f'{self.package}/{self.subfolder}/{self.interface}.h'

    @property
    def pubsub_header(self):
        return f'{self.package}/{self.subfolder}/{self.interface}PubSubTypes.h'

    @property
    def identifier(self):
        """A C identifier unique to the type, e.g. geometry_msgs__msg__Twist."""
        return f'{self.package}__{self.subfolder}__{self.name}'

    def is_empty(self):
        """Whether the .msg had no fields and only the dummy member exists."""
        return len(self.fields) == 1 and self.fields[0].name == EMPTY_STRUCTURE_MEMBER


@dataclasses.dataclass
class ServiceInfo:
    """A service: its request and response types."""

    package: str
    name: str
    request: TypeInfo
    response: TypeInfo
    subfolder: str = 'srv'  # 'action' for an action's SendGoal and GetResult.

    @property
    def ros_name(self):
        return f'{self.package}/{self.subfolder}/{self.name}'


@dataclasses.dataclass
class ActionInfo:
    """An action: its goal, result and feedback and what rosidl derives from them (the
    SendGoal and GetResult services and the FeedbackMessage)."""

    package: str
    name: str
    goal: TypeInfo
    result: TypeInfo
    feedback: TypeInfo
    send_goal: ServiceInfo
    get_result: ServiceInfo
    feedback_message: TypeInfo

    @property
    def ros_name(self):
        return f'{self.package}/action/{self.name}'

    def types(self):
        """Every struct of the action, in the order rosidl defines them."""
        return [self.goal, self.result, self.feedback, self.send_goal.request,
                self.send_goal.response, self.get_result.request, self.get_result.response,
                self.feedback_message]


def snake_case(name):
    """Convert a CamelCase interface name to the snake_case header name ROS uses.

    An underscore goes before an upper-case letter that starts a lower-case
    run, and between a lower-case letter or digit and an upper-case letter:
    UVCoordinate gives uv_coordinate and TFMessage gives tf_message.
    """
    name = re.sub(r'(.)([A-Z][a-z]+)', r'\1_\2', name)
    name = re.sub(r'([a-z0-9])([A-Z])', r'\1_\2', name)
    return name.lower()


def interface_header(package, subfolder, interface):
    """The path of the generated header for an interface, e.g. geometry_msgs/msg/twist.hpp."""
    return f'{package}/{subfolder}/{snake_case(interface)}.hpp'


def _describe_base(idl_type):
    """Return (kind, string_capacity, nested_type) for a non-container IDL type."""
    if isinstance(idl_type, definition.BasicType):
        if idl_type.typename not in BASIC_KINDS:
            raise ValueError(f'unsupported IDL type {idl_type.typename}')
        return BASIC_KINDS[idl_type.typename], 0, ''
    if isinstance(idl_type, definition.AbstractWString):
        bound = idl_type.maximum_size if isinstance(idl_type, definition.BoundedWString) else 0
        return 'WString', bound, ''
    if isinstance(idl_type, definition.AbstractString):
        bound = idl_type.maximum_size if isinstance(idl_type, definition.BoundedString) else 0
        return 'String', bound, ''
    if isinstance(idl_type, definition.NamespacedType):
        return 'Nested', 0, '/'.join(idl_type.namespaced_name())
    raise ValueError(f'unsupported IDL type {idl_type!r}')


def _describe_member(member):
    idl_type = member.type
    container, capacity = 'None', 0
    if isinstance(idl_type, definition.Array):
        container, capacity = 'Array', idl_type.size
        idl_type = idl_type.value_type
    elif isinstance(idl_type, definition.BoundedSequence):
        container, capacity = 'BoundedSequence', idl_type.maximum_size
        idl_type = idl_type.value_type
    elif isinstance(idl_type, definition.UnboundedSequence):
        container = 'UnboundedSequence'
        idl_type = idl_type.value_type
    kind, string_capacity, nested = _describe_base(idl_type)
    default = None
    if member.has_annotation('default'):
        default = member.get_annotation_value('default')['value']
    return Field(member.name, kind, container, capacity, string_capacity, nested, default)


def _describe_message(message, subfolder, interface):
    namespaced = message.structure.namespaced_type
    fields = [_describe_member(m) for m in message.structure.members]
    constants = [Constant(c.name, _describe_base(c.type)[0], c.value) for c in message.constants]
    return TypeInfo(namespaced.namespaces[0], subfolder, namespaced.name, interface,
                    fields, constants)


def idl_files(root):
    """Every .idl below root as a path relative to it, msg, then srv, then action, sorted."""
    root = pathlib.Path(root)
    found = sorted(root.glob('*/msg/*.idl')) + sorted(root.glob('*/srv/*.idl'))
    found += sorted(root.glob('*/action/*.idl'))
    return [p.relative_to(root) for p in found]


def _describe_action(action, interface):
    def service(definition_service):
        request = _describe_message(definition_service.request_message, 'action', interface)
        response = _describe_message(definition_service.response_message, 'action', interface)
        name = definition_service.namespaced_type.name
        return ServiceInfo(request.package, name, request, response, 'action')
    return ActionInfo(action.namespaced_type.namespaces[0], interface,
                      _describe_message(action.goal, 'action', interface),
                      _describe_message(action.result, 'action', interface),
                      _describe_message(action.feedback, 'action', interface),
                      service(action.send_goal_service), service(action.get_result_service),
                      _describe_message(action.feedback_message, 'action', interface))


def load_all(root):
    """Parse every .idl below root; return (types by ros_name, services, actions). An action's
    structs are in types; its SendGoal and GetResult services are not in services."""
    root = pathlib.Path(root)
    types, services, actions = {}, [], []
    for relative in idl_files(root):
        subfolder, interface = relative.parts[1], relative.stem
        content = parse_idl_file(definition.IdlLocator(root, relative)).content
        for message in content.get_elements_of_type(definition.Message):
            info = _describe_message(message, subfolder, interface)
            types[info.ros_name] = info
        for service in content.get_elements_of_type(definition.Service):
            request = _describe_message(service.request_message, subfolder, interface)
            response = _describe_message(service.response_message, subfolder, interface)
            types[request.ros_name] = request
            types[response.ros_name] = response
            services.append(ServiceInfo(request.package, interface, request, response))
        for action in content.get_elements_of_type(definition.Action):
            info = _describe_action(action, interface)
            for t in info.types():
                types[t.ros_name] = t
            actions.append(info)
    for info in types.values():
        for field in info.fields:
            if field.nested_type and field.nested_type not in types:
                raise ValueError(f'{info.ros_name}.{field.name}: unknown type {field.nested_type}')
    return types, services, actions


def load(root):
    """Parse every .idl below root; return (types by ros_name, services)."""
    types, services, _ = load_all(root)
    return types, services
