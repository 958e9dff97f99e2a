from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TuningOptions")


@_attrs_define
class TuningOptions:
    """Where the MVC rig's belts sit, as fractions of the segment from its proximal joint (default 0.9).

    Attributes:
        femur_belt_fraction (float | None | Unset):
        tibia_belt_fraction (float | None | Unset):
    """

    femur_belt_fraction: float | None | Unset = UNSET
    tibia_belt_fraction: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        femur_belt_fraction: float | None | Unset
        if isinstance(self.femur_belt_fraction, Unset):
            femur_belt_fraction = UNSET
        else:
            femur_belt_fraction = self.femur_belt_fraction

        tibia_belt_fraction: float | None | Unset
        if isinstance(self.tibia_belt_fraction, Unset):
            tibia_belt_fraction = UNSET
        else:
            tibia_belt_fraction = self.tibia_belt_fraction

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if femur_belt_fraction is not UNSET:
            field_dict["femur_belt_fraction"] = femur_belt_fraction
        if tibia_belt_fraction is not UNSET:
            field_dict["tibia_belt_fraction"] = tibia_belt_fraction

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_femur_belt_fraction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        femur_belt_fraction = _parse_femur_belt_fraction(d.pop("femur_belt_fraction", UNSET))

        def _parse_tibia_belt_fraction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tibia_belt_fraction = _parse_tibia_belt_fraction(d.pop("tibia_belt_fraction", UNSET))

        tuning_options = cls(
            femur_belt_fraction=femur_belt_fraction,
            tibia_belt_fraction=tibia_belt_fraction,
        )

        return tuning_options
