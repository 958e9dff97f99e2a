from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.seed_convention import SeedConvention

T = TypeVar("T", bound="SeedPosture")


@_attrs_define
class SeedPosture:
    """A posture in the study's ("seed") convention, degrees as the study prints
    them (Appendix C, Table 4-3): the hip angle between thigh and torso line,
    the hip abduction angle, the included knee angle (180 = straight) and the
    included ankle angle. Ranges are the model's coordinate ranges mapped
    through the relations above (GET /v1/model).

        Attributes:
            ankle (float): Included shank-foot angle, degrees (0 to 180; 90 = foot square to the shank). Example: 88.7.
            convention (SeedConvention): The `convention` tag of a posture in the study's angles.
            hip_abduction (float): Hip abduction angle, degrees (-30 to 210; 90 = thigh straight ahead). Example: 94.6.
            hip_flexion (float): Thigh to torso line, degrees (60 to 300). Example: 121.5.
            knee (float): Included knee angle, degrees (60 to 190; 180 = straight). Example: 144.3.
    """

    ankle: float
    convention: SeedConvention
    hip_abduction: float
    hip_flexion: float
    knee: float

    def to_dict(self) -> dict[str, Any]:
        ankle = self.ankle

        convention = self.convention.value

        hip_abduction = self.hip_abduction

        hip_flexion = self.hip_flexion

        knee = self.knee

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "ankle": ankle,
                "convention": convention,
                "hip_abduction": hip_abduction,
                "hip_flexion": hip_flexion,
                "knee": knee,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        ankle = d.pop("ankle")

        convention = SeedConvention(d.pop("convention"))

        hip_abduction = d.pop("hip_abduction")

        hip_flexion = d.pop("hip_flexion")

        knee = d.pop("knee")

        seed_posture = cls(
            ankle=ankle,
            convention=convention,
            hip_abduction=hip_abduction,
            hip_flexion=hip_flexion,
            knee=knee,
        )

        return seed_posture
