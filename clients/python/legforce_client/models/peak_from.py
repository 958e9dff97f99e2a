from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PeakFrom")


@_attrs_define
class PeakFrom:
    """Where a peak was read (file inputs only).

    Attributes:
        file (str): The file as the request named it.
        time_ms (float): Time of the peak, ms.
        what (str): What was read: e.g. `rcforc interface 2 master mag`, `curve`.
    """

    file: str
    time_ms: float
    what: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        file = self.file

        time_ms = self.time_ms

        what = self.what

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "file": file,
                "time_ms": time_ms,
                "what": what,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        file = d.pop("file")

        time_ms = d.pop("time_ms")

        what = d.pop("what")

        peak_from = cls(
            file=file,
            time_ms=time_ms,
            what=what,
        )

        peak_from.additional_properties = d
        return peak_from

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
