from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.per_side_b_tree_map_string_f64_left import PerSideBTreeMapStringF64Left
    from ..models.per_side_b_tree_map_string_f64_right import PerSideBTreeMapStringF64Right


T = TypeVar("T", bound="PerSideBTreeMapStringF64")


@_attrs_define
class PerSideBTreeMapStringF64:
    """A value per leg; a leg not solved is left out.

    Attributes:
        left (PerSideBTreeMapStringF64Left | Unset):
        right (PerSideBTreeMapStringF64Right | Unset):
    """

    left: PerSideBTreeMapStringF64Left | Unset = UNSET
    right: PerSideBTreeMapStringF64Right | Unset = UNSET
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
        from ..models.per_side_b_tree_map_string_f64_left import PerSideBTreeMapStringF64Left  # noqa: PLC0415
        from ..models.per_side_b_tree_map_string_f64_right import PerSideBTreeMapStringF64Right  # noqa: PLC0415

        d = dict(src_dict)
        _left = d.pop("left", UNSET)
        left: PerSideBTreeMapStringF64Left | Unset
        if isinstance(_left, Unset):
            left = UNSET
        else:
            left = PerSideBTreeMapStringF64Left.from_dict(_left)

        _right = d.pop("right", UNSET)
        right: PerSideBTreeMapStringF64Right | Unset
        if isinstance(_right, Unset):
            right = UNSET
        else:
            right = PerSideBTreeMapStringF64Right.from_dict(_right)

        per_side_b_tree_map_string_f64 = cls(
            left=left,
            right=right,
        )

        per_side_b_tree_map_string_f64.additional_properties = d
        return per_side_b_tree_map_string_f64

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
