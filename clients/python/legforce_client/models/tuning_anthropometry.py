from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TuningAnthropometry")


@_attrs_define
class TuningAnthropometry:
    """The subject's body: mass and stature as [`Anthropometry`] takes them (the same
    rule), plus the study's other measures (Table 3-1), accepted and not used.

        Attributes:
            mass_kg (float):  Example: 73.3.
            stature_cm (float):  Example: 178.2.
            age_yr (float | None | Unset):
            buttock_knee_length_cm (float | None | Unset):
            hip_breadth_cm (float | None | Unset):
            knee_height_cm (float | None | Unset):
    """

    mass_kg: float
    stature_cm: float
    age_yr: float | None | Unset = UNSET
    buttock_knee_length_cm: float | None | Unset = UNSET
    hip_breadth_cm: float | None | Unset = UNSET
    knee_height_cm: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mass_kg = self.mass_kg

        stature_cm = self.stature_cm

        age_yr: float | None | Unset
        if isinstance(self.age_yr, Unset):
            age_yr = UNSET
        else:
            age_yr = self.age_yr

        buttock_knee_length_cm: float | None | Unset
        if isinstance(self.buttock_knee_length_cm, Unset):
            buttock_knee_length_cm = UNSET
        else:
            buttock_knee_length_cm = self.buttock_knee_length_cm

        hip_breadth_cm: float | None | Unset
        if isinstance(self.hip_breadth_cm, Unset):
            hip_breadth_cm = UNSET
        else:
            hip_breadth_cm = self.hip_breadth_cm

        knee_height_cm: float | None | Unset
        if isinstance(self.knee_height_cm, Unset):
            knee_height_cm = UNSET
        else:
            knee_height_cm = self.knee_height_cm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mass_kg": mass_kg,
                "stature_cm": stature_cm,
            }
        )
        if age_yr is not UNSET:
            field_dict["age_yr"] = age_yr
        if buttock_knee_length_cm is not UNSET:
            field_dict["buttock_knee_length_cm"] = buttock_knee_length_cm
        if hip_breadth_cm is not UNSET:
            field_dict["hip_breadth_cm"] = hip_breadth_cm
        if knee_height_cm is not UNSET:
            field_dict["knee_height_cm"] = knee_height_cm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        mass_kg = d.pop("mass_kg")

        stature_cm = d.pop("stature_cm")

        def _parse_age_yr(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        age_yr = _parse_age_yr(d.pop("age_yr", UNSET))

        def _parse_buttock_knee_length_cm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        buttock_knee_length_cm = _parse_buttock_knee_length_cm(d.pop("buttock_knee_length_cm", UNSET))

        def _parse_hip_breadth_cm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_breadth_cm = _parse_hip_breadth_cm(d.pop("hip_breadth_cm", UNSET))

        def _parse_knee_height_cm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_height_cm = _parse_knee_height_cm(d.pop("knee_height_cm", UNSET))

        tuning_anthropometry = cls(
            mass_kg=mass_kg,
            stature_cm=stature_cm,
            age_yr=age_yr,
            buttock_knee_length_cm=buttock_knee_length_cm,
            hip_breadth_cm=hip_breadth_cm,
            knee_height_cm=knee_height_cm,
        )

        return tuning_anthropometry
