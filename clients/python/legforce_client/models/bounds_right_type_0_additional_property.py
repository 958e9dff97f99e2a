from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="BoundsRightType0AdditionalProperty")


@_attrs_define
class BoundsRightType0AdditionalProperty:
    """Activation bounds of one muscle, dimensionless (force over strength).

    Attributes:
        lower (float | None | Unset): Lower bound, 0 to 1 (default 0): a measured co-contraction, at most full
            activation.
        upper (float | None | Unset): Upper bound, at least the lower (default none).
    """

    lower: float | None | Unset = UNSET
    upper: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        lower: float | None | Unset
        if isinstance(self.lower, Unset):
            lower = UNSET
        else:
            lower = self.lower

        upper: float | None | Unset
        if isinstance(self.upper, Unset):
            upper = UNSET
        else:
            upper = self.upper

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if lower is not UNSET:
            field_dict["lower"] = lower
        if upper is not UNSET:
            field_dict["upper"] = upper

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_lower(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        lower = _parse_lower(d.pop("lower", UNSET))

        def _parse_upper(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        upper = _parse_upper(d.pop("upper", UNSET))

        bounds_right_type_0_additional_property = cls(
            lower=lower,
            upper=upper,
        )

        return bounds_right_type_0_additional_property
