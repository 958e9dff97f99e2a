from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="RunSubjectOutcome")


@_attrs_define
class RunSubjectOutcome:
    """
    Attributes:
        status (str): pending, succeeded, failed, skipped or held (held back by an earlier failure on
            unchanged data; `error` is that failure's reason).
        subject_id (int):
        error (None | str | Unset):
        held_since (None | str | Unset): For status held: when the failure that holds the subject back happened (RFC
            3339).
        profile_id (int | None | Unset):
    """

    status: str
    subject_id: int
    error: None | str | Unset = UNSET
    held_since: None | str | Unset = UNSET
    profile_id: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        status = self.status

        subject_id = self.subject_id

        error: None | str | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        else:
            error = self.error

        held_since: None | str | Unset
        if isinstance(self.held_since, Unset):
            held_since = UNSET
        else:
            held_since = self.held_since

        profile_id: int | None | Unset
        if isinstance(self.profile_id, Unset):
            profile_id = UNSET
        else:
            profile_id = self.profile_id

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "status": status,
                "subject_id": subject_id,
            }
        )
        if error is not UNSET:
            field_dict["error"] = error
        if held_since is not UNSET:
            field_dict["held_since"] = held_since
        if profile_id is not UNSET:
            field_dict["profile_id"] = profile_id

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        status = d.pop("status")

        subject_id = d.pop("subject_id")

        def _parse_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error = _parse_error(d.pop("error", UNSET))

        def _parse_held_since(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        held_since = _parse_held_since(d.pop("held_since", UNSET))

        def _parse_profile_id(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        profile_id = _parse_profile_id(d.pop("profile_id", UNSET))

        run_subject_outcome = cls(
            status=status,
            subject_id=subject_id,
            error=error,
            held_since=held_since,
            profile_id=profile_id,
        )

        run_subject_outcome.additional_properties = d
        return run_subject_outcome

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
