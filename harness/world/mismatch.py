"""Plant mismatch: a perturbed copy of an aircraft's JSBSim model, for JSBSim to fly.

The model folder is copied into a temporary folder and its XML rewritten there; JSBSim
parses it once at load, after which the copy is removed. The controller's model
(``harness.control.models``) is untouched, so it flies a plant it knows only nominally.

How each factor is applied to the XML (``<aerodynamics>``, ``<mass_balance>``):

- ``lift``, ``drag``, ``side_force``: every ``<function>`` of the ``LIFT``/``DRAG``/``SIDE``
  axis (wind frame) or ``Z``/``X``/``Y`` axis (stability or body frame) is multiplied by the
  factor (wrapped as ``<product><value>k</value>…</product>``);
- ``rolling_moment``, ``pitching_moment``, ``yawing_moment``: likewise the ``ROLL``,
  ``PITCH`` and ``YAW`` axes;
- ``control``: every ``<property>`` naming a surface position (``fcs/*elevator*``,
  ``fcs/*aileron*``, ``fcs/*rudder*`` ``-pos-rad``/``-pos-norm``) used as a term of an
  expression is replaced by k times itself — the control derivatives of a model affine in
  the surfaces (the RCAM's). Surfaces that are table breakpoints are left alone; a factor
  that finds no term is an error;
- ``mass``: ``<emptywt>`` and every ``<pointmass>``'s ``<weight>``;
- ``inertia``: ``<ixx>``, ``<iyy>``, ``<izz>``, ``<ixy>``, ``<ixz>``, ``<iyz>``.
"""

import contextlib
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

from harness.catalog import ModelLocation
from harness.errors import ModelError
from harness.scenario.mismatch import MismatchSpec

_AXES = {
    "lift": ("LIFT", "Z"),
    "drag": ("DRAG", "X"),
    "side_force": ("SIDE", "Y"),
    "rolling_moment": ("ROLL",),
    "pitching_moment": ("PITCH",),
    "yawing_moment": ("YAW",),
}
_SURFACE = re.compile(r"^fcs/[a-z-]*(elevator|aileron|rudder)[a-z-]*-pos-(rad|norm|deg)$")
_INERTIA = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
_EXPRESSIONS = {"sum", "product", "difference", "quotient"}


@contextlib.contextmanager
def flown_model(location: ModelLocation, spec: MismatchSpec | None) -> Iterator[ModelLocation]:
    """The model JSBSim should load: ``location`` itself when nominal, else a perturbed
    copy that exists while the context is open.

    Raises
    ------
    ModelError
        When the model's XML cannot be perturbed as asked.
    """
    if spec is None or spec.nominal:
        yield location
        return
    with tempfile.TemporaryDirectory(prefix="harness-mismatch-") as tmp:
        folder = Path(tmp) / location.name
        shutil.copytree(location.aircraft_dir / location.name, folder)
        xml = folder / f"{location.name}.xml"
        tree = ET.parse(xml)
        perturb(tree.getroot(), spec, location.name)
        tree.write(xml, encoding="utf-8", xml_declaration=True)
        yield ModelLocation(location.name, Path(tmp), location.root_dir, location.project)


def perturb(root: ET.Element, spec: MismatchSpec, name: str = "") -> dict[str, int]:
    """Apply the factors to a model's ``<fdm_config>`` element in place.

    Returns
    -------
    dict[str, int]
        How many XML elements each non-unit factor scaled.
    """
    counts: dict[str, int] = {}
    aero = root.find("aerodynamics")
    if aero is None or aero.get("file"):
        raise ModelError(f"model {name!r}: mismatch needs the <aerodynamics> section inline")
    for field, axes in _AXES.items():
        k = getattr(spec, field)
        if k != 1.0:
            counts[field] = sum(
                _scale_function(f, k)
                for axis in aero.findall("axis")
                if axis.get("name", "").upper() in axes
                for f in axis.findall("function")
            )
    if spec.control != 1.0:
        counts["control"] = _scale_surfaces(aero, spec.control)
    mass = root.find("mass_balance")
    if spec.mass != 1.0 and mass is not None:
        weights = [e for e in (mass.find("emptywt"),) if e is not None]
        weights += [w for p in mass.findall("pointmass") for w in p.findall("weight")]
        counts["mass"] = sum(_scale_text(e, spec.mass) for e in weights)
    if spec.inertia != 1.0 and mass is not None:
        counts["inertia"] = sum(
            _scale_text(e, spec.inertia) for tag in _INERTIA for e in mass.findall(tag)
        )
    for field, n in counts.items():
        if n == 0:
            raise ModelError(
                f"model {name!r}: mismatch.{field} = {getattr(spec, field):g} found nothing "
                "to scale in the model's XML"
            )
    return counts


def _scale_function(function: ET.Element, k: float) -> int:
    """Multiply a ``<function>``'s expression by ``k`` (1 when done)."""
    body = [c for c in function if c.tag != "description"]
    if len(body) != 1:
        return 0
    (expr,) = body
    product = ET.Element("product")
    ET.SubElement(product, "value").text = repr(k)
    product.append(expr)
    function.remove(expr)
    function.append(product)
    return 1


def _scale_surfaces(aero: ET.Element, k: float) -> int:
    """Replace each surface-position term of an expression by ``k`` times it."""
    n = 0
    for parent in list(aero.iter()):
        if parent.tag not in _EXPRESSIONS:
            continue
        for i, child in enumerate(list(parent)):
            if child.tag == "property" and _SURFACE.match((child.text or "").strip()):
                product = ET.Element("product")
                ET.SubElement(product, "value").text = repr(k)
                product.append(child)
                parent.remove(child)
                parent.insert(i, product)
                n += 1
    return n


def _scale_text(element: ET.Element, k: float) -> int:
    """Multiply a numeric element's text by ``k`` (1 when done)."""
    element.text = f" {float((element.text or '0').strip()) * k!r} "
    return 1
