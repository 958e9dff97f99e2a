from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Anthropometry")


@_attrs_define
class Anthropometry:
    """A subject's anthropometry, as the model scales to it: body mass, stature and
    the three distances between joint centres (the study's Table 3-4), cm. The
    segments must lie within 0.5 to 2 times the model's baseline (16.7, 39.58 and 43.0 cm).

        Attributes:
            femur_cm (float): Hip joint centre to knee joint centre, cm (19.79 to 79.16). Example: 42.8.
            hip_to_hip_cm (float): Hip joint centre to hip joint centre (inter H-point distance), cm (8.35 to 33.4).
                Example: 16.7.
            leg_cm (float): Knee joint centre to ankle joint centre, cm (21.5 to 86). Example: 41.2.
            mass_kg (float): Body mass, kg (20 to 300). Example: 74.4.
            stature_cm (float): Standing height, cm (100 to 250). Example: 178.4.
    """

    femur_cm: float
    hip_to_hip_cm: float
    leg_cm: float
    mass_kg: float
    stature_cm: float

    def to_dict(self) -> dict[str, Any]:
        femur_cm = self.femur_cm

        hip_to_hip_cm = self.hip_to_hip_cm

        leg_cm = self.leg_cm

        mass_kg = self.mass_kg

        stature_cm = self.stature_cm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "femur_cm": femur_cm,
                "hip_to_hip_cm": hip_to_hip_cm,
                "leg_cm": leg_cm,
                "mass_kg": mass_kg,
                "stature_cm": stature_cm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        femur_cm = d.pop("femur_cm")

        hip_to_hip_cm = d.pop("hip_to_hip_cm")

        leg_cm = d.pop("leg_cm")

        mass_kg = d.pop("mass_kg")

        stature_cm = d.pop("stature_cm")

        anthropometry = cls(
            femur_cm=femur_cm,
            hip_to_hip_cm=hip_to_hip_cm,
            leg_cm=leg_cm,
            mass_kg=mass_kg,
            stature_cm=stature_cm,
        )

        return anthropometry
