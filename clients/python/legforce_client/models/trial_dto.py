from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.pedal import Pedal
    from ..models.seed_posture import SeedPosture


T = TypeVar("T", bound="TrialDto")


@_attrs_define
class TrialDto:
    """One braking/bracing trial of a session.

    Attributes:
        pedal (Pedal): Footplate loads as the study reports them (Appendix C): what the subject
            exerts on the plate, X forward and Y down, N, and the torque about the
            plate's Z axis at the foot centre, N m. Both forces are non-negative in this
            convention (a subject pushes the plate; the study measured no pull), the
            torque may have either sign. Two-foot bracing values are the plate totals.
        posture (SeedPosture): A posture in the study's ("seed") convention, degrees as the study prints
            them (Appendix C, Table 4-3): the hip angle between thigh and torso line,
            the hip abduction angle, the included knee angle (180 = straight) and the
            included ankle angle. Ranges are the model's coordinate ranges mapped
            through the relations above (GET /v1/model).
        test (str): A condition name: `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`. Example:
            one_foot_braking_max_90.
    """

    pedal: Pedal
    posture: SeedPosture
    test: str

    def to_dict(self) -> dict[str, Any]:
        pedal = self.pedal.to_dict()

        posture = self.posture.to_dict()

        test = self.test

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pedal": pedal,
                "posture": posture,
                "test": test,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pedal import Pedal  # noqa: PLC0415
        from ..models.seed_posture import SeedPosture  # noqa: PLC0415

        d = dict(src_dict)
        pedal = Pedal.from_dict(d.pop("pedal"))

        posture = SeedPosture.from_dict(d.pop("posture"))

        test = d.pop("test")

        trial_dto = cls(
            pedal=pedal,
            posture=posture,
            test=test,
        )

        return trial_dto
