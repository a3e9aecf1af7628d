"""The rospy nodes' parameter readers (tb3_fsr.params) on a dict of resolved names, no ROS master: every kind
takes good values and its default, refuses the wrong type, values out of range and a missing required one,
each error naming the resolved parameter as the C++ readers do."""
import math
from dataclasses import dataclass

import pytest

from tb3_fsr import params as p
from tb3_fsr.log_odds_grid import LogOddsParams
from tb3_fsr.scan_matching import MatcherParams

NODE = "/ns/node"


def source(**values):
    """The node's private parameters `values` ("a__b" stands for a/b)."""
    return p.ParamSource({"%s/%s" % (NODE, k.replace("__", "/")): v for k, v in values.items()}.__getitem__, NODE)


def error(read, *args, **values):
    with pytest.raises(p.ParamError) as e:
        read(source(**values), *args)
    return str(e.value)


def test_names_resolve_as_ros_names():
    src = p.ParamSource({"/ns/node/rate": 1.0, "/ns/rate": 2.0, "/rate": 3.0}.__getitem__, NODE)
    assert [p.finite_param(src, n, 0.0) for n in ("~rate", "rate", "/rate")] == [1.0, 2.0, 3.0]


@pytest.mark.parametrize("read, good, default", [
    (p.string_param, "odom", "map"),
    (p.bool_param, False, True),
    (p.finite_param, -2.5, 1.0),
    (p.positive_param, 0.25, 1.0),
    (p.non_negative_param, 0.0, 1.0),
    (p.positive_int_param, 1, 5),
    (p.non_negative_int_param, 0, 5),
    (p.seed_param, 2 ** 32 - 1, 1),
])
def test_scalar_kinds_read_values_and_defaults(read, good, default):
    assert read(source(x=good), "~x", default) == good
    assert read(source(), "~x", default) == default


def test_an_unset_string_may_default_to_none():
    assert p.string_param(source(), "~profile", None) is None


def test_numbers_come_as_floats():
    value = p.positive_param(source(rate=20), "~rate", 10.0)
    assert value == 20.0 and isinstance(value, float)


@pytest.mark.parametrize("read, value, message", [
    (p.string_param, 5, "/ns/node/x must be a string (got 5)"),
    (p.bool_param, "yes", "/ns/node/x must be true or false (got 'yes')"),
    (p.bool_param, 1, "/ns/node/x must be true or false (got 1)"),
    (p.finite_param, "fast", "/ns/node/x must be a number (got 'fast')"),
    (p.finite_param, True, "/ns/node/x must be a number (got True)"),
    (p.positive_param, [1.0], "/ns/node/x must be a number (got [1.0])"),
    (p.positive_int_param, 2.0, "/ns/node/x must be an integer (got 2)"),
    (p.non_negative_int_param, "3", "/ns/node/x must be an integer (got '3')"),
    (p.seed_param, 1.5, "/ns/node/x must be an integer (got 1.5)"),
    (p.string_list_param, "a", "/ns/node/x must be a list of strings (got 'a')"),
    (p.string_list_param, ["a", 1], "/ns/node/x must be a list of strings (got ['a', 1])"),
])
def test_wrong_type_is_an_error(read, value, message):
    assert error(read, "~x", *([] if read is p.string_list_param else [None]), x=value) == message


@pytest.mark.parametrize("read, value, message", [
    (p.finite_param, math.nan, "/ns/node/x must be a finite number (got nan)"),
    (p.finite_param, -math.inf, "/ns/node/x must be a finite number (got -inf)"),
    (p.positive_param, -1, "/ns/node/x must be a number > 0 (got -1)"),
    (p.positive_param, 0.0, "/ns/node/x must be a number > 0 (got 0)"),
    (p.positive_param, math.inf, "/ns/node/x must be a finite number (got inf)"),
    (p.non_negative_param, -0.01, "/ns/node/x must be a number >= 0 (got -0.01)"),
    (p.positive_int_param, 0, "/ns/node/x must be an integer >= 1 (got 0)"),
    (p.non_negative_int_param, -1, "/ns/node/x must be an integer >= 0 (got -1)"),
    (p.seed_param, -1, "/ns/node/x must be an integer >= 0 and < 2^32 (got -1)"),
    (p.seed_param, 2 ** 32, "/ns/node/x must be an integer >= 0 and < 2^32 (got 4294967296)"),
])
def test_out_of_range_is_an_error(read, value, message):
    assert error(read, "~x", 1, x=value) == message


@pytest.mark.parametrize("read", [p.string_param, p.bool_param, p.finite_param, p.positive_param,
                                  p.non_negative_param, p.positive_int_param, p.non_negative_int_param,
                                  p.seed_param, p.string_list_param])
def test_missing_required_is_an_error(read):
    assert error(read, "~goal/x", p.REQUIRED).startswith("/ns/node/goal/x is required (")


def test_string_lists():
    assert p.string_list_param(source(x=["/planner", "/io_linearization"]), "~x") == ["/planner", "/io_linearization"]
    assert p.string_list_param(source(), "~x") == []
    assert p.string_list_param(source(x=[]), "~x", ["a"]) == []


def test_finite_lists():
    assert p.finite_list_param(source(x=[1, -2.5, 0]), "~x", [0.0, 0.0, 0.0], 3) == [1.0, -2.5, 0.0]
    assert p.finite_list_param(source(), "~x", [0.0, 0.0, 0.0], 3) == [0.0, 0.0, 0.0]
    assert p.finite_list_param(source(), "~x", None, 3) is None
    for bad in ([1, 2], [1, 2, math.nan], [1, "a", 3], "1 2 3", [1, 2, True]):
        assert error(p.finite_list_param, "~x", None, 3, x=bad).startswith(
            "/ns/node/x must be a list of 3 finite numbers (got ")
    assert error(p.finite_list_param, "~x", p.REQUIRED, 3) == "/ns/node/x is required (a list of 3 finite numbers)"


def test_namespaces():
    src = p.ParamSource({"/planner": {"seed": 1, "time_budget": 1.0}, "/x": 3}.__getitem__, NODE)
    assert p.namespace_param(src, "/planner") == {"seed": 1, "time_budget": 1.0}
    assert p.namespace_param(src, "/absent") == {}
    with pytest.raises(p.ParamError, match=r"^/x must be a namespace of parameters \(got 3\)$"):
        p.namespace_param(src, "/x")


def test_require_valid_names_the_namespace():
    bad = LogOddsParams(p_hit=0.3)
    with pytest.raises(p.ParamError, match=r"^/ns/node: need p_miss < 0.5 < p_hit"):
        p.require_valid(source(), "~", bad)
    assert p.require_valid(source(), "~", LogOddsParams()) == LogOddsParams()


def test_dataclass_params_reads_each_field_by_its_type():
    assert p.dataclass_params(source(), MatcherParams, "~matcher") == MatcherParams()
    got = p.dataclass_params(source(matcher__sigma=0.05, matcher__min_inliers=80), MatcherParams, "~matcher")
    assert (got.sigma, got.min_inliers) == (0.05, 80)
    assert p.dataclass_params(source(p_hit=0.8), LogOddsParams, "~").p_hit == 0.8
    assert error(p.dataclass_params, MatcherParams, "~matcher", matcher__min_inliers=60.5) == (
        "/ns/node/matcher/min_inliers must be an integer (got 60.5)")
    assert error(p.dataclass_params, MatcherParams, "~matcher", matcher__sigma="wide") == (
        "/ns/node/matcher/sigma must be a number (got 'wide')")
    assert error(p.dataclass_params, MatcherParams, "~matcher", matcher__sigma=-0.02) == (
        "/ns/node/matcher: scan matcher parameter sigma must be positive, got -0.02")


def test_dataclass_fields_without_default_are_required():
    @dataclass
    class Needs:
        frame: str
        enabled: bool = True

        def validate(self):
            pass

    assert p.dataclass_params(source(frame="map"), Needs, "~") == Needs("map", True)
    assert error(p.dataclass_params, Needs, "~") == "/ns/node/frame is required (a string)"
    assert error(p.dataclass_params, Needs, "~", frame="map", enabled="no") == (
        "/ns/node/enabled must be true or false (got 'no')")


def test_param_errors_are_value_errors():
    assert issubclass(p.ParamError, ValueError)
