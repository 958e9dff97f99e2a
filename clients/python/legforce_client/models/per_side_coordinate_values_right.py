from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PerSideCoordinateValuesRight")


@_attrs_define
class PerSideCoordinateValuesRight:
    """A value per leg coordinate (OpenSim names and signs).

    Attributes:
        ankle_angle (float):
        hip_adduction (float):
        hip_flexion (float):
        hip_rotation (float):
        knee_angle (float):
        subtalar_angle (float):
    """

    ankle_angle: float
    hip_adduction: float
    hip_flexion: float
    hip_rotation: float
    knee_angle: float
    subtalar_angle: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        ankle_angle = self.ankle_angle

        hip_adduction = self.hip_adduction

        hip_flexion = self.hip_flexion

        hip_rotation = self.hip_rotation

        knee_angle = self.knee_angle

        subtalar_angle = self.subtalar_angle

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "ankle_angle": ankle_angle,
                "hip_adduction": hip_adduction,
                "hip_flexion": hip_flexion,
                "hip_rotation": hip_rotation,
                "knee_angle": knee_angle,
                "subtalar_angle": subtalar_angle,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        ankle_angle = d.pop("ankle_angle")

        hip_adduction = d.pop("hip_adduction")

        hip_flexion = d.pop("hip_flexion")

        hip_rotation = d.pop("hip_rotation")

        knee_angle = d.pop("knee_angle")

        subtalar_angle = d.pop("subtalar_angle")

        per_side_coordinate_values_right = cls(
            ankle_angle=ankle_angle,
            hip_adduction=hip_adduction,
            hip_flexion=hip_flexion,
            hip_rotation=hip_rotation,
            knee_angle=knee_angle,
            subtalar_angle=subtalar_angle,
        )

        per_side_coordinate_values_right.additional_properties = d
        return per_side_coordinate_values_right

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
