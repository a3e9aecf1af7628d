"""Node parameters for the rospy nodes, the rules of the C++ layer (include/tb3_fsr/common/params.h): one reader
per kind of value, each naming the resolved parameter in its error ("/route_driver/rate must be a number > 0 (got
-1)"); a parameter set with the wrong type is an error (rospy.get_param would hand it on); a node's main reads
its parameters inside exit_on_param_error(), which logs the error with rospy.logfatal and exits 1.

The readers take a ParamSource, so they run without a ROS master in tests: node_params() is the running node's
parameter server, ParamSource(dict.__getitem__, "/node") a dict of resolved names."""
import contextlib
import dataclasses
import math
import typing

import rosgraph.names
import rospy

# The default of a parameter that must be set.
REQUIRED = object()


class ParamError(ValueError):
    pass


class ParamSource:
    """Where the readers find values: `lookup(resolved_name)` returns the value or raises KeyError. Names
    resolve as ROS names do for the node `node` (its resolved name): "~rate" is <node>/rate, "rate" lies in
    the node's namespace, "/planner" stays."""

    def __init__(self, lookup, node):
        self.lookup = lookup
        self.node = node

    def resolve(self, name):
        return rosgraph.names.resolve_name(name, self.node)


def node_params():
    """The running node's parameters (after rospy.init_node)."""
    return ParamSource(rospy.get_param, rospy.get_name())


def _shown(value):
    return "%g" % value if isinstance(value, float) else repr(value)


def _read(src, name, default, accepts, type_name):
    """The value of `name` (`default` when not set; ParamError when required); ParamError when set with a
    value that `accepts` refuses."""
    resolved = src.resolve(name)
    try:
        value = src.lookup(resolved)
    except KeyError:
        if default is REQUIRED:
            raise ParamError("%s is required (%s)" % (resolved, type_name)) from None
        return default
    if not accepts(value):
        raise ParamError("%s must be %s (got %s)" % (resolved, type_name, _shown(value)))
    return value


def _reject(src, name, what, value):
    raise ParamError("%s must be %s (got %s)" % (src.resolve(name), what, _shown(value)))


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _is_int(value):
    return isinstance(value, int) and not isinstance(value, bool)


def string_param(src, name, default):
    """A string (`default`, which may be None, when not set)."""
    return _read(src, name, default, lambda v: isinstance(v, str), "a string")


def bool_param(src, name, default):
    return _read(src, name, default, lambda v: isinstance(v, bool), "true or false")


def finite_param(src, name, default):
    """A finite number, as a float (an integer value is read as one)."""
    value = _read(src, name, default, _is_number, "a number")
    if not math.isfinite(value):
        _reject(src, name, "a finite number", value)
    return float(value)


def positive_param(src, name, default):
    value = finite_param(src, name, default)
    if not value > 0.0:
        _reject(src, name, "a number > 0", value)
    return value


def non_negative_param(src, name, default):
    value = finite_param(src, name, default)
    if not value >= 0.0:
        _reject(src, name, "a number >= 0", value)
    return value


def positive_int_param(src, name, default):
    """An integer >= 1 (counts, sizes)."""
    value = _read(src, name, default, _is_int, "an integer")
    if value < 1:
        _reject(src, name, "an integer >= 1", value)
    return value


def non_negative_int_param(src, name, default):
    """An integer >= 0 (counts where 0 switches a feature off)."""
    value = _read(src, name, default, _is_int, "an integer")
    if value < 0:
        _reject(src, name, "an integer >= 0", value)
    return value


def seed_param(src, name, default):
    """A random seed: an integer in [0, 2^32), as the C++ nodes' uint32 seeds."""
    value = _read(src, name, default, _is_int, "an integer")
    if not 0 <= value < 2 ** 32:
        _reject(src, name, "an integer >= 0 and < 2^32", value)
    return value


def string_list_param(src, name, default=()):
    """A list of strings (`default` as a list when not set)."""
    value = _read(src, name, default, lambda v: isinstance(v, list) and all(isinstance(s, str) for s in v),
                  "a list of strings")
    return list(value)


def finite_list_param(src, name, default, size):
    """A list of `size` finite numbers, as floats, e.g. a pose [x, y, yaw] (`default`, which may be
    None, when not set)."""
    value = _read(src, name, default,
                  lambda v: isinstance(v, list) and len(v) == size
                  and all(_is_number(x) and math.isfinite(x) for x in v), "a list of %d finite numbers" % size)
    return None if value is None else [float(v) for v in value]


def namespace_param(src, name):
    """Every parameter under `name` as a dict (empty when none is set)."""
    return _read(src, name, {}, lambda v: isinstance(v, dict), "a namespace of parameters")


def require_valid(src, namespace, params):
    """Checks `params` with its validate() (which raises ValueError); ParamError "<namespace>: <error>" when
    it fails, `namespace` resolved."""
    try:
        params.validate()
    except ValueError as e:
        raise ParamError("%s: %s" % (src.resolve(namespace), e)) from None
    return params


def _integer_param(src, name, default):
    # Integer fields of a validated dataclass: validate() checks their range.
    return _read(src, name, default, _is_int, "an integer")


_FIELD_READERS = {float: finite_param, int: _integer_param, bool: bool_param, str: string_param}


def dataclass_params(src, cls, namespace):
    """A parameter dataclass (float, int, bool and str fields, a validate() method) read from the parameters
    under `namespace` ("~": the node's own, "~matcher": <node>/matcher/*), each field by the reader of its
    type with the field's default, then validated."""
    hints = typing.get_type_hints(cls)
    prefix = namespace if namespace.endswith(("~", "/")) else namespace + "/"

    def read(field):
        default = REQUIRED if field.default is dataclasses.MISSING else field.default
        return _FIELD_READERS[hints[field.name]](src, prefix + field.name, default)

    return require_valid(src, namespace, cls(**{f.name: read(f) for f in dataclasses.fields(cls)}))


@contextlib.contextmanager
def exit_on_param_error():
    """Around a node's parameter reading in its main: a ParamError is logged as FATAL
    ("invalid parameter: ...", as the C++ nodes do) and the node exits 1."""
    try:
        yield
    except ParamError as e:
        rospy.logfatal("invalid parameter: %s", e)
        raise SystemExit(1)
