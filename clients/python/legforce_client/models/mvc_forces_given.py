from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="MvcForcesGiven")


@_attrs_define
class MvcForcesGiven:
    """MVC peak forces, N, each optional.

    Attributes:
        hip_abduction (float | None | Unset):
        hip_adduction (float | None | Unset):
        hip_extension (float | None | Unset):
        hip_flexion (float | None | Unset):
        knee_extension (float | None | Unset):
        knee_flexion (float | None | Unset):
    """

    hip_abduction: float | None | Unset = UNSET
    hip_adduction: float | None | Unset = UNSET
    hip_extension: float | None | Unset = UNSET
    hip_flexion: float | None | Unset = UNSET
    knee_extension: float | None | Unset = UNSET
    knee_flexion: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        hip_abduction: float | None | Unset
        if isinstance(self.hip_abduction, Unset):
            hip_abduction = UNSET
        else:
            hip_abduction = self.hip_abduction

        hip_adduction: float | None | Unset
        if isinstance(self.hip_adduction, Unset):
            hip_adduction = UNSET
        else:
            hip_adduction = self.hip_adduction

        hip_extension: float | None | Unset
        if isinstance(self.hip_extension, Unset):
            hip_extension = UNSET
        else:
            hip_extension = self.hip_extension

        hip_flexion: float | None | Unset
        if isinstance(self.hip_flexion, Unset):
            hip_flexion = UNSET
        else:
            hip_flexion = self.hip_flexion

        knee_extension: float | None | Unset
        if isinstance(self.knee_extension, Unset):
            knee_extension = UNSET
        else:
            knee_extension = self.knee_extension

        knee_flexion: float | None | Unset
        if isinstance(self.knee_flexion, Unset):
            knee_flexion = UNSET
        else:
            knee_flexion = self.knee_flexion

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if hip_abduction is not UNSET:
            field_dict["hip_abduction"] = hip_abduction
        if hip_adduction is not UNSET:
            field_dict["hip_adduction"] = hip_adduction
        if hip_extension is not UNSET:
            field_dict["hip_extension"] = hip_extension
        if hip_flexion is not UNSET:
            field_dict["hip_flexion"] = hip_flexion
        if knee_extension is not UNSET:
            field_dict["knee_extension"] = knee_extension
        if knee_flexion is not UNSET:
            field_dict["knee_flexion"] = knee_flexion

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_hip_abduction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_abduction = _parse_hip_abduction(d.pop("hip_abduction", UNSET))

        def _parse_hip_adduction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_adduction = _parse_hip_adduction(d.pop("hip_adduction", UNSET))

        def _parse_hip_extension(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_extension = _parse_hip_extension(d.pop("hip_extension", UNSET))

        def _parse_hip_flexion(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_flexion = _parse_hip_flexion(d.pop("hip_flexion", UNSET))

        def _parse_knee_extension(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_extension = _parse_knee_extension(d.pop("knee_extension", UNSET))

        def _parse_knee_flexion(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_flexion = _parse_knee_flexion(d.pop("knee_flexion", UNSET))

        mvc_forces_given = cls(
            hip_abduction=hip_abduction,
            hip_adduction=hip_adduction,
            hip_extension=hip_extension,
            hip_flexion=hip_flexion,
            knee_extension=knee_extension,
            knee_flexion=knee_flexion,
        )

        return mvc_forces_given
