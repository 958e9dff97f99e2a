from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="ModelMuscle")


@_attrs_define
class ModelMuscle:
    """
    Attributes:
        name (str): Table A1 name, without side suffix. Example: Soleus.
        pcsa_cm2 (float): Physiological cross-sectional area, cm².
        pennation_deg (float):
        strength_n (float): Table A1 strength (maximum isometric force), N.
        group (None | str | Unset): Table 4-1 strength group (null: Piriformis, in no group).
    """

    name: str
    pcsa_cm2: float
    pennation_deg: float
    strength_n: float
    group: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        pcsa_cm2 = self.pcsa_cm2

        pennation_deg = self.pennation_deg

        strength_n = self.strength_n

        group: None | str | Unset
        if isinstance(self.group, Unset):
            group = UNSET
        else:
            group = self.group

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "pcsa_cm2": pcsa_cm2,
                "pennation_deg": pennation_deg,
                "strength_N": strength_n,
            }
        )
        if group is not UNSET:
            field_dict["group"] = group

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        pcsa_cm2 = d.pop("pcsa_cm2")

        pennation_deg = d.pop("pennation_deg")

        strength_n = d.pop("strength_N")

        def _parse_group(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        group = _parse_group(d.pop("group", UNSET))

        model_muscle = cls(
            name=name,
            pcsa_cm2=pcsa_cm2,
            pennation_deg=pennation_deg,
            strength_n=strength_n,
            group=group,
        )

        model_muscle.additional_properties = d
        return model_muscle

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
