from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.per_side_emg_leg_left import PerSideEmgLegLeft
    from ..models.per_side_emg_leg_right import PerSideEmgLegRight


T = TypeVar("T", bound="PerSideEmgLeg")


@_attrs_define
class PerSideEmgLeg:
    """A value per leg; a leg not solved is left out.

    Attributes:
        left (PerSideEmgLegLeft | Unset): What the measured activations did on one leg.
        right (PerSideEmgLegRight | Unset): What the measured activations did on one leg.
    """

    left: PerSideEmgLegLeft | Unset = UNSET
    right: PerSideEmgLegRight | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        left: dict[str, Any] | Unset = UNSET
        if not isinstance(self.left, Unset):
            left = self.left.to_dict()

        right: dict[str, Any] | Unset = UNSET
        if not isinstance(self.right, Unset):
            right = self.right.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.per_side_emg_leg_left import PerSideEmgLegLeft  # noqa: PLC0415
        from ..models.per_side_emg_leg_right import PerSideEmgLegRight  # noqa: PLC0415

        d = dict(src_dict)
        _left = d.pop("left", UNSET)
        left: PerSideEmgLegLeft | Unset
        if isinstance(_left, Unset):
            left = UNSET
        else:
            left = PerSideEmgLegLeft.from_dict(_left)

        _right = d.pop("right", UNSET)
        right: PerSideEmgLegRight | Unset
        if isinstance(_right, Unset):
            right = UNSET
        else:
            right = PerSideEmgLegRight.from_dict(_right)

        per_side_emg_leg = cls(
            left=left,
            right=right,
        )

        per_side_emg_leg.additional_properties = d
        return per_side_emg_leg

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
