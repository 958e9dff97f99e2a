from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.group import Group
from ..models.side import Side
from ..types import UNSET, Unset

T = TypeVar("T", bound="MuscleForce")


@_attrs_define
class MuscleForce:
    """One muscle of one leg.

    Attributes:
        activation (float): Force over strength, dimensionless: within strength at 1 or below.
        force_n (float): Muscle force, N (>= 0).
        length_m (float): Muscle-tendon path length at the posture, m.
        mass_kg (float): Muscle mass at the posture, 1056 kg/m^3 x PCSA x cos(pennation) x length, kg.
        name (str): Table A1 name. Example: Soleus.
        side (Side): A leg.
        strength_n (float): The strength used (Table A1 times the strength factors), N.
        group (Group | None | Unset):
    """

    activation: float
    force_n: float
    length_m: float
    mass_kg: float
    name: str
    side: Side
    strength_n: float
    group: Group | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        activation = self.activation

        force_n = self.force_n

        length_m = self.length_m

        mass_kg = self.mass_kg

        name = self.name

        side = self.side.value

        strength_n = self.strength_n

        group: None | str | Unset
        if isinstance(self.group, Unset):
            group = UNSET
        elif isinstance(self.group, Group):
            group = self.group.value
        else:
            group = self.group

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "activation": activation,
                "force_N": force_n,
                "length_m": length_m,
                "mass_kg": mass_kg,
                "name": name,
                "side": side,
                "strength_N": strength_n,
            }
        )
        if group is not UNSET:
            field_dict["group"] = group

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        activation = d.pop("activation")

        force_n = d.pop("force_N")

        length_m = d.pop("length_m")

        mass_kg = d.pop("mass_kg")

        name = d.pop("name")

        side = Side(d.pop("side"))

        strength_n = d.pop("strength_N")

        def _parse_group(data: object) -> Group | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                group_type_1 = Group(data)

                return group_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Group | None | Unset, data)

        group = _parse_group(d.pop("group", UNSET))

        muscle_force = cls(
            activation=activation,
            force_n=force_n,
            length_m=length_m,
            mass_kg=mass_kg,
            name=name,
            side=side,
            strength_n=strength_n,
            group=group,
        )

        muscle_force.additional_properties = d
        return muscle_force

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
