from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.model_coordinate import ModelCoordinate
    from ..models.model_info_conventions import ModelInfoConventions
    from ..models.model_muscle import ModelMuscle


T = TypeVar("T", bound="ModelInfo")


@_attrs_define
class ModelInfo:
    """
    Attributes:
        conventions (ModelInfoConventions): Units and sign conventions, one sentence per topic.
        coordinates (list[ModelCoordinate]):
        muscles (list[ModelMuscle]):
    """

    conventions: ModelInfoConventions
    coordinates: list[ModelCoordinate]
    muscles: list[ModelMuscle]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        conventions = self.conventions.to_dict()

        coordinates = []
        for coordinates_item_data in self.coordinates:
            coordinates_item = coordinates_item_data.to_dict()
            coordinates.append(coordinates_item)

        muscles = []
        for muscles_item_data in self.muscles:
            muscles_item = muscles_item_data.to_dict()
            muscles.append(muscles_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "conventions": conventions,
                "coordinates": coordinates,
                "muscles": muscles,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_coordinate import ModelCoordinate  # noqa: PLC0415
        from ..models.model_info_conventions import ModelInfoConventions  # noqa: PLC0415
        from ..models.model_muscle import ModelMuscle  # noqa: PLC0415

        d = dict(src_dict)
        conventions = ModelInfoConventions.from_dict(d.pop("conventions"))

        coordinates = []
        _coordinates = d.pop("coordinates")
        for coordinates_item_data in _coordinates:
            coordinates_item = ModelCoordinate.from_dict(coordinates_item_data)

            coordinates.append(coordinates_item)

        muscles = []
        _muscles = d.pop("muscles")
        for muscles_item_data in _muscles:
            muscles_item = ModelMuscle.from_dict(muscles_item_data)

            muscles.append(muscles_item)

        model_info = cls(
            conventions=conventions,
            coordinates=coordinates,
            muscles=muscles,
        )

        model_info.additional_properties = d
        return model_info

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
