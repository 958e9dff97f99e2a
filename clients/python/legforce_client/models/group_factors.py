from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="GroupFactors")


@_attrs_define
class GroupFactors:
    """Strength factors per Table 4-1 group; each multiplies the Table A1 strengths of
    its group's muscles. An absent group keeps factor 1. Above 0, at most 10.

        Attributes:
            hip_abductors (float | None | Unset):  Example: 0.554.
            hip_adductors (float | None | Unset):  Example: 0.593.
            knee_extensors (float | None | Unset):  Example: 0.561.
            knee_flexors (float | None | Unset):  Example: 0.6225.
    """

    hip_abductors: float | None | Unset = UNSET
    hip_adductors: float | None | Unset = UNSET
    knee_extensors: float | None | Unset = UNSET
    knee_flexors: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        hip_abductors: float | None | Unset
        if isinstance(self.hip_abductors, Unset):
            hip_abductors = UNSET
        else:
            hip_abductors = self.hip_abductors

        hip_adductors: float | None | Unset
        if isinstance(self.hip_adductors, Unset):
            hip_adductors = UNSET
        else:
            hip_adductors = self.hip_adductors

        knee_extensors: float | None | Unset
        if isinstance(self.knee_extensors, Unset):
            knee_extensors = UNSET
        else:
            knee_extensors = self.knee_extensors

        knee_flexors: float | None | Unset
        if isinstance(self.knee_flexors, Unset):
            knee_flexors = UNSET
        else:
            knee_flexors = self.knee_flexors

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if hip_abductors is not UNSET:
            field_dict["hip_abductors"] = hip_abductors
        if hip_adductors is not UNSET:
            field_dict["hip_adductors"] = hip_adductors
        if knee_extensors is not UNSET:
            field_dict["knee_extensors"] = knee_extensors
        if knee_flexors is not UNSET:
            field_dict["knee_flexors"] = knee_flexors

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_hip_abductors(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_abductors = _parse_hip_abductors(d.pop("hip_abductors", UNSET))

        def _parse_hip_adductors(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_adductors = _parse_hip_adductors(d.pop("hip_adductors", UNSET))

        def _parse_knee_extensors(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_extensors = _parse_knee_extensors(d.pop("knee_extensors", UNSET))

        def _parse_knee_flexors(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_flexors = _parse_knee_flexors(d.pop("knee_flexors", UNSET))

        group_factors = cls(
            hip_abductors=hip_abductors,
            hip_adductors=hip_adductors,
            knee_extensors=knee_extensors,
            knee_flexors=knee_flexors,
        )

        return group_factors
