from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PerSideJointForcesRight")


@_attrs_define
class PerSideJointForcesRight:
    """Forces at the three joints of a leg, [x, y, z], N.

    Attributes:
        ankle (list[float]):
        hip (list[float]):
        knee (list[float]):
    """

    ankle: list[float]
    hip: list[float]
    knee: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        ankle = self.ankle

        hip = self.hip

        knee = self.knee

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "ankle": ankle,
                "hip": hip,
                "knee": knee,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        ankle = cast(list[float], d.pop("ankle"))

        hip = cast(list[float], d.pop("hip"))

        knee = cast(list[float], d.pop("knee"))

        per_side_joint_forces_right = cls(
            ankle=ankle,
            hip=hip,
            knee=knee,
        )

        per_side_joint_forces_right.additional_properties = d
        return per_side_joint_forces_right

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
