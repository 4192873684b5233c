"""Model descriptions by JSBSim model name."""

from harness.control.aerosonde import AerosondeModel
from harness.control.model import AircraftModel
from harness.control.rcam import RcamModel
from harness.errors import ModelError

MODELS: dict[str, type[AircraftModel]] = {"rcam": RcamModel, "aerosonde": AerosondeModel}


def model_for(name: str) -> AircraftModel:
    """The controller's description of a JSBSim model.

    Raises
    ------
    ModelError
        For a model without a description; the message lists the described ones.
    """
    try:
        return MODELS[name]()
    except KeyError:
        raise ModelError(
            f"the energy-based controller has no model description of {name!r}; "
            f"described models: {', '.join(sorted(MODELS))}"
        ) from None
