from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="FileUnits")


@_attrs_define
class FileUnits:
    """The units of the file's values, declared (nothing is guessed).

    Attributes:
        time (str): Time unit: `ms`, `s` or `us` (the peak's time is reported in ms).
        force (None | str | Unset): Force unit, for a force input: `kN`, `N` or `MN`.
        moment (None | str | Unset): Moment unit, for a moment input: `N m`, `kN mm`, `N mm` or `kN m`.
    """

    time: str
    force: None | str | Unset = UNSET
    moment: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        time = self.time

        force: None | str | Unset
        if isinstance(self.force, Unset):
            force = UNSET
        else:
            force = self.force

        moment: None | str | Unset
        if isinstance(self.moment, Unset):
            moment = UNSET
        else:
            moment = self.moment

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "time": time,
            }
        )
        if force is not UNSET:
            field_dict["force"] = force
        if moment is not UNSET:
            field_dict["moment"] = moment

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time = d.pop("time")

        def _parse_force(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        force = _parse_force(d.pop("force", UNSET))

        def _parse_moment(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        moment = _parse_moment(d.pop("moment", UNSET))

        file_units = cls(
            time=time,
            force=force,
            moment=moment,
        )

        return file_units
