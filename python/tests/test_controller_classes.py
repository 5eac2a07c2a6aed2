"""Every controller type of the registry has its Python class, generated from the registry
(python/src/control.cpp): named after the type, a subclass of Controller, taking the type's
gains as keywords with the registry's defaults, and the class Scenario.controller() gives."""
import numpy as np
import pytest

import bindings_support
from bindings_support import CONDITION1

ext = bindings_support.extension()

TYPES = ext.controller_types()


def class_name(type_):
    """The type's name in CamelCase: 'fdo-ntsmc' -> 'FdoNtsmc'."""
    return "".join(word[:1].upper() + word[1:] for word in type_.split("-"))


def scenario_with_every_type():
    """Condition 1 with one controller of each registered type, at its defaults."""
    text = CONDITION1.read_text()
    text = text[:text.index("\ncontrollers:")] + "\ncontrollers:\n"
    text += "".join(f"  {t}: {{}}\n" for t in TYPES)
    return ext.Scenario.from_text(text, "<every type>", str(CONDITION1.parent))


def test_the_registry_has_more_than_the_papers_three():
    assert TYPES[:3] == ["fdo-ntsmc", "ntsmc", "bsmc"] and len(TYPES) > 3


@pytest.mark.parametrize("type_", TYPES)
def test_every_registered_type_has_its_class(type_):
    cls = getattr(ext, class_name(type_))
    assert issubclass(cls, ext.Controller) and cls is not ext.Controller
    assert class_name(type_) in ext.Controller.__doc__
    c = cls()
    assert (c.type, c.name, c.dofs) == (type_, type_, ["x", "y", "z", "theta", "psi"])
    # The same gains, in the same order, as Controller(type) with the registry's defaults
    reference = ext.Controller(type_)
    assert list(c.gains) == list(reference.gains)
    for key, value in reference.gains.items():
        np.testing.assert_array_equal(c.gains[key], value, err_msg=key)
        # each one a keyword-only argument with its default, and described in the class's doc
        assert f"{key}: ArrayLike = {float(value[0])!r}" in cls.__init__.__doc__
        assert f"\n      {key} (" in cls.__doc__


@pytest.mark.parametrize("type_", TYPES)
def test_a_class_checks_its_gains_as_a_scenario_does(type_):
    cls = getattr(ext, class_name(type_))
    first = next(iter(ext.Controller(type_).gains))
    with pytest.raises(ValueError, match=rf"^{class_name(type_)}\(\): key '[\w-]+\.{first}': "
                                         r"value 'NaN': expected a finite number"):
        cls(**{first: float("nan")})
    with pytest.raises(TypeError):
        cls(no_such_gain=1.0)
    with pytest.raises(TypeError):
        cls(None, 1e-3, 1.0)  # gains are keyword-only
    changed = cls(**{first: ext.Controller(type_).gains[first]})  # an (N,) array is accepted
    assert list(changed.gains) == list(ext.Controller(type_).gains)


def test_scenario_controllers_come_as_their_types_class():
    scenario = scenario_with_every_type()
    assert scenario.controller_names == TYPES
    for type_ in TYPES:
        c = scenario.controller(type_)
        assert type(c) is getattr(ext, class_name(type_)), type_
        assert c.type == type_
