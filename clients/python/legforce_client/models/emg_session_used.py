from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="EmgSessionUsed")


@_attrs_define
class EmgSessionUsed:
    """The stored session whose EMG a prediction used.

    Attributes:
        session_id (int):
        subject_id (int):
        trial (str): The session's trial (test name).
        clamped_to_zero (list[str] | Unset): Channels whose stored value was below 0 (baseline noise, down to -0.01) and
            was used as 0.
    """

    session_id: int
    subject_id: int
    trial: str
    clamped_to_zero: list[str] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        session_id = self.session_id

        subject_id = self.subject_id

        trial = self.trial

        clamped_to_zero: list[str] | Unset = UNSET
        if not isinstance(self.clamped_to_zero, Unset):
            clamped_to_zero = self.clamped_to_zero

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "session_id": session_id,
                "subject_id": subject_id,
                "trial": trial,
            }
        )
        if clamped_to_zero is not UNSET:
            field_dict["clamped_to_zero"] = clamped_to_zero

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        session_id = d.pop("session_id")

        subject_id = d.pop("subject_id")

        trial = d.pop("trial")

        clamped_to_zero = cast(list[str], d.pop("clamped_to_zero", UNSET))

        emg_session_used = cls(
            session_id=session_id,
            subject_id=subject_id,
            trial=trial,
            clamped_to_zero=clamped_to_zero,
        )

        emg_session_used.additional_properties = d
        return emg_session_used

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
