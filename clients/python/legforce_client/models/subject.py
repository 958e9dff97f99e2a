from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.anthropometry import Anthropometry


T = TypeVar("T", bound="Subject")


@_attrs_define
class Subject:
    """
    Attributes:
        anthropometry (Anthropometry): A subject's anthropometry, as the model scales to it: body mass, stature and
            the three distances between joint centres (the study's Table 3-4), cm. The
            segments must lie within 0.5 to 2 times the model's baseline (16.7, 39.58 and 43.0 cm).
        created_at (str): UTC, RFC 3339.
        id (int):
        updated_at (str):
        label (None | str | Unset):
        name (None | str | Unset):
    """

    anthropometry: Anthropometry
    created_at: str
    id: int
    updated_at: str
    label: None | str | Unset = UNSET
    name: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        anthropometry = self.anthropometry.to_dict()

        created_at = self.created_at

        id = self.id

        updated_at = self.updated_at

        label: None | str | Unset
        if isinstance(self.label, Unset):
            label = UNSET
        else:
            label = self.label

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "anthropometry": anthropometry,
                "created_at": created_at,
                "id": id,
                "updated_at": updated_at,
            }
        )
        if label is not UNSET:
            field_dict["label"] = label
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.anthropometry import Anthropometry  # noqa: PLC0415

        d = dict(src_dict)
        anthropometry = Anthropometry.from_dict(d.pop("anthropometry"))

        created_at = d.pop("created_at")

        id = d.pop("id")

        updated_at = d.pop("updated_at")

        def _parse_label(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        label = _parse_label(d.pop("label", UNSET))

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        subject = cls(
            anthropometry=anthropometry,
            created_at=created_at,
            id=id,
            updated_at=updated_at,
            label=label,
            name=name,
        )

        subject.additional_properties = d
        return subject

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
