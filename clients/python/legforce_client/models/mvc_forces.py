from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="MvcForces")


@_attrs_define
class MvcForces:
    """Table 3-5: peak force of each isometric MVC test, N (0 to 10000).

    Attributes:
        hip_abduction (float):  Example: 228.0.
        hip_adduction (float):  Example: 268.0.
        hip_extension (float):  Example: 553.0.
        hip_flexion (float):  Example: 262.0.
        knee_extension (float):  Example: 645.0.
        knee_flexion (float):  Example: 301.0.
    """

    hip_abduction: float
    hip_adduction: float
    hip_extension: float
    hip_flexion: float
    knee_extension: float
    knee_flexion: float

    def to_dict(self) -> dict[str, Any]:
        hip_abduction = self.hip_abduction

        hip_adduction = self.hip_adduction

        hip_extension = self.hip_extension

        hip_flexion = self.hip_flexion

        knee_extension = self.knee_extension

        knee_flexion = self.knee_flexion

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "hip_abduction": hip_abduction,
                "hip_adduction": hip_adduction,
                "hip_extension": hip_extension,
                "hip_flexion": hip_flexion,
                "knee_extension": knee_extension,
                "knee_flexion": knee_flexion,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hip_abduction = d.pop("hip_abduction")

        hip_adduction = d.pop("hip_adduction")

        hip_extension = d.pop("hip_extension")

        hip_flexion = d.pop("hip_flexion")

        knee_extension = d.pop("knee_extension")

        knee_flexion = d.pop("knee_flexion")

        mvc_forces = cls(
            hip_abduction=hip_abduction,
            hip_adduction=hip_adduction,
            hip_extension=hip_extension,
            hip_flexion=hip_flexion,
            knee_extension=knee_extension,
            knee_flexion=knee_flexion,
        )

        return mvc_forces
