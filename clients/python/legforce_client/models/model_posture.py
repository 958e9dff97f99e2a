from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="ModelPosture")


@_attrs_define
class ModelPosture:
    """A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
    adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
    positive in dorsiflexion. Each within the model's range (GET /v1/model).

        Attributes:
            ankle_angle (float):  Example: 10.0.
            hip_adduction (float):  Example: -5.0.
            hip_flexion (float):  Example: 60.0.
            hip_rotation (float):  Example: 0.0.
            knee_angle (float):  Example: -40.0.
            subtalar_angle (float):  Example: 0.0.
    """

    ankle_angle: float
    hip_adduction: float
    hip_flexion: float
    hip_rotation: float
    knee_angle: float
    subtalar_angle: float

    def to_dict(self) -> dict[str, Any]:
        ankle_angle = self.ankle_angle

        hip_adduction = self.hip_adduction

        hip_flexion = self.hip_flexion

        hip_rotation = self.hip_rotation

        knee_angle = self.knee_angle

        subtalar_angle = self.subtalar_angle

        field_dict: dict[str, Any] = {}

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

        model_posture = cls(
            ankle_angle=ankle_angle,
            hip_adduction=hip_adduction,
            hip_flexion=hip_flexion,
            hip_rotation=hip_rotation,
            knee_angle=knee_angle,
            subtalar_angle=subtalar_angle,
        )

        return model_posture
