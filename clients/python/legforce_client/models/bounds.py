from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bounds_left_type_0 import BoundsLeftType0
    from ..models.bounds_right_type_0 import BoundsRightType0


T = TypeVar("T", bound="Bounds")


@_attrs_define
class Bounds:
    """Activation bounds per leg, per Table A1 muscle.

    Attributes:
        left (BoundsLeftType0 | None | Unset): Per Table A1 muscle: its activation bounds.
        right (BoundsRightType0 | None | Unset): Per Table A1 muscle: its activation bounds.
    """

    left: BoundsLeftType0 | None | Unset = UNSET
    right: BoundsRightType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.bounds_left_type_0 import BoundsLeftType0  # noqa: PLC0415
        from ..models.bounds_right_type_0 import BoundsRightType0  # noqa: PLC0415

        left: dict[str, Any] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, BoundsLeftType0):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, BoundsRightType0):
            right = self.right.to_dict()
        else:
            right = self.right

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.bounds_left_type_0 import BoundsLeftType0  # noqa: PLC0415
        from ..models.bounds_right_type_0 import BoundsRightType0  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_left(data: object) -> BoundsLeftType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                left_type_0 = BoundsLeftType0.from_dict(data)

                return left_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoundsLeftType0 | None | Unset, data)

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> BoundsRightType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                right_type_0 = BoundsRightType0.from_dict(data)

                return right_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoundsRightType0 | None | Unset, data)

        right = _parse_right(d.pop("right", UNSET))

        bounds = cls(
            left=left,
            right=right,
        )

        return bounds
