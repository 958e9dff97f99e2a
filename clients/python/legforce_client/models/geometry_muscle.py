from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="GeometryMuscle")


@_attrs_define
class GeometryMuscle:
    """One muscle: the path of each of its OpenSim elements through the points active at the posture.

    Attributes:
        name (str): Table A1 name, as in a prediction's `muscles[].name`. Example: Soleus.
        paths_m (list[list[list[float]]]): Per element, its path points in order, m, pelvis frame.
    """

    name: str
    paths_m: list[list[list[float]]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        paths_m = []
        for paths_m_item_data in self.paths_m:
            paths_m_item = []
            for paths_m_item_item_data in paths_m_item_data:
                paths_m_item_item = paths_m_item_item_data

                paths_m_item.append(paths_m_item_item)

            paths_m.append(paths_m_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "paths_m": paths_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        paths_m = []
        _paths_m = d.pop("paths_m")
        for paths_m_item_data in _paths_m:
            paths_m_item = []
            _paths_m_item = paths_m_item_data
            for paths_m_item_item_data in _paths_m_item:
                paths_m_item_item = cast(list[float], paths_m_item_item_data)

                paths_m_item.append(paths_m_item_item)

            paths_m.append(paths_m_item)

        geometry_muscle = cls(
            name=name,
            paths_m=paths_m,
        )

        geometry_muscle.additional_properties = d
        return geometry_muscle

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
