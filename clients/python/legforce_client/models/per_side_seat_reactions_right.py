from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PerSideSeatReactionsRight")


@_attrs_define
class PerSideSeatReactionsRight:
    """The seat's reaction on one thigh (the `"seat": "thigh"` contact).

    Attributes:
        normal_n (float): Normal force on the thigh, up (world +Y), N, never negative.
        point_femur_m (list[float]): Where it acts, femur frame, m.
        tangential_n (list[float]): Friction on the thigh, [x, z] (world: forward, right), N; zero without friction.
    """

    normal_n: float
    point_femur_m: list[float]
    tangential_n: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        normal_n = self.normal_n

        point_femur_m = self.point_femur_m

        tangential_n = self.tangential_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "normal_N": normal_n,
                "point_femur_m": point_femur_m,
                "tangential_N": tangential_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        normal_n = d.pop("normal_N")

        point_femur_m = cast(list[float], d.pop("point_femur_m"))

        tangential_n = cast(list[float], d.pop("tangential_N"))

        per_side_seat_reactions_right = cls(
            normal_n=normal_n,
            point_femur_m=point_femur_m,
            tangential_n=tangential_n,
        )

        per_side_seat_reactions_right.additional_properties = d
        return per_side_seat_reactions_right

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
