from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.anthropometry import Anthropometry


T = TypeVar("T", bound="SubjectInput")


@_attrs_define
class SubjectInput:
    """A subject to create, or the full replacement in an update.

    Attributes:
        anthropometry (Anthropometry): A subject's anthropometry, as the model scales to it: body mass, stature and
            the three distances between joint centres (the study's Table 3-4), cm. The
            segments must lie within 0.5 to 2 times the model's baseline (16.7, 39.58 and 43.0 cm).
        label (None | str | Unset):
        name (None | str | Unset):
    """

    anthropometry: Anthropometry
    label: None | str | Unset = UNSET
    name: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        anthropometry = self.anthropometry.to_dict()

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

        field_dict.update(
            {
                "anthropometry": anthropometry,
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

        subject_input = cls(
            anthropometry=anthropometry,
            label=label,
            name=name,
        )

        return subject_input
