from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.session_input_emg_additional_property import SessionInputEmgAdditionalProperty


T = TypeVar("T", bound="SessionInputEmg")


@_attrs_define
class SessionInputEmg:
    """Per test name (a trial's or an MVC test), per EMG channel (MG, LG, SOL, TA, RF,
    VL, VM, AL, BFLH, BFSH, GMED, GMAX): activation as a fraction of the channel's
    maximum, -0.01..1.

    """

    additional_properties: dict[str, SessionInputEmgAdditionalProperty] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:

        field_dict: dict[str, Any] = {}
        for prop_name, prop in self.additional_properties.items():
            field_dict[prop_name] = prop.to_dict()

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.session_input_emg_additional_property import SessionInputEmgAdditionalProperty  # noqa: PLC0415

        d = dict(src_dict)
        session_input_emg = cls()

        additional_properties = {}
        for prop_name, prop_dict in d.items():
            additional_property = SessionInputEmgAdditionalProperty.from_dict(prop_dict)

            additional_properties[prop_name] = additional_property

        session_input_emg.additional_properties = additional_properties
        return session_input_emg

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> SessionInputEmgAdditionalProperty:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: SessionInputEmgAdditionalProperty) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
