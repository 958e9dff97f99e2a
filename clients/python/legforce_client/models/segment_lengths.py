from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="SegmentLengths")


@_attrs_define
class SegmentLengths:
    """Hip-joint-centre to hip-joint-centre, hip to knee centre (at knee_angle 0),
    knee to ankle centre; metres.

        Attributes:
            femur_m (float): 0.1979 to 0.7916 m. Example: 0.3958.
            hip_to_hip_m (float): 0.0835 to 0.334 m. Example: 0.167.
            leg_m (float): 0.215 to 0.86 m. Example: 0.43.
    """

    femur_m: float
    hip_to_hip_m: float
    leg_m: float

    def to_dict(self) -> dict[str, Any]:
        femur_m = self.femur_m

        hip_to_hip_m = self.hip_to_hip_m

        leg_m = self.leg_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "femur_m": femur_m,
                "hip_to_hip_m": hip_to_hip_m,
                "leg_m": leg_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        femur_m = d.pop("femur_m")

        hip_to_hip_m = d.pop("hip_to_hip_m")

        leg_m = d.pop("leg_m")

        segment_lengths = cls(
            femur_m=femur_m,
            hip_to_hip_m=hip_to_hip_m,
            leg_m=leg_m,
        )

        return segment_lengths
