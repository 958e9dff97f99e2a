from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="SegmentsCm")


@_attrs_define
class SegmentsCm:
    """Table 3-4: distances between joint centres, cm. Where a subject enters (a
    prediction's `subject`, moment arms, tuning) each is 0.5 to 2 times the model's
    baseline (16.7, 39.58 and 43.0 cm).

        Attributes:
            femur_cm (float): Hip to knee joint centre. Example: 42.8.
            hip_to_hip_cm (float): Inter H-point (hip joint centre) distance. Example: 16.7.
            leg_cm (float): Knee to ankle joint centre. Example: 41.2.
    """

    femur_cm: float
    hip_to_hip_cm: float
    leg_cm: float

    def to_dict(self) -> dict[str, Any]:
        femur_cm = self.femur_cm

        hip_to_hip_cm = self.hip_to_hip_cm

        leg_cm = self.leg_cm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "femur_cm": femur_cm,
                "hip_to_hip_cm": hip_to_hip_cm,
                "leg_cm": leg_cm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        femur_cm = d.pop("femur_cm")

        hip_to_hip_cm = d.pop("hip_to_hip_cm")

        leg_cm = d.pop("leg_cm")

        segments_cm = cls(
            femur_cm=femur_cm,
            hip_to_hip_cm=hip_to_hip_cm,
            leg_cm=leg_cm,
        )

        return segments_cm
