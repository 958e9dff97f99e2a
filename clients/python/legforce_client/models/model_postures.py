from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.model_convention import ModelConvention
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_posture import ModelPosture


T = TypeVar("T", bound="ModelPostures")


@_attrs_define
class ModelPostures:
    """Postures in the model's coordinates, per leg: `left` may be left out to
    mirror `right` (the same coordinates), and a leg that is solved must have one.

        Attributes:
            convention (ModelConvention): The `convention` tag of a posture in the model's coordinates.
            left (ModelPosture | None | Unset):
            right (ModelPosture | None | Unset):
    """

    convention: ModelConvention
    left: ModelPosture | None | Unset = UNSET
    right: ModelPosture | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.model_posture import ModelPosture  # noqa: PLC0415

        convention = self.convention.value

        left: dict[str, Any] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, ModelPosture):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, ModelPosture):
            right = self.right.to_dict()
        else:
            right = self.right

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "convention": convention,
            }
        )
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_posture import ModelPosture  # noqa: PLC0415

        d = dict(src_dict)
        convention = ModelConvention(d.pop("convention"))

        def _parse_left(data: object) -> ModelPosture | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                left_type_1 = ModelPosture.from_dict(data)

                return left_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ModelPosture | None | Unset, data)

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> ModelPosture | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                right_type_1 = ModelPosture.from_dict(data)

                return right_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ModelPosture | None | Unset, data)

        right = _parse_right(d.pop("right", UNSET))

        model_postures = cls(
            convention=convention,
            left=left,
            right=right,
        )

        return model_postures
