from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.moment_arm_result import MomentArmResult


T = TypeVar("T", bound="MomentArmResponse")


@_attrs_define
class MomentArmResponse:
    """
    Attributes:
        coordinates (list[str]): The six coordinates, in order.
        muscles (list[str]): The 35 Table A1 muscles, in order.
        results (list[MomentArmResult]): One per posture, in the request's order.
    """

    coordinates: list[str]
    muscles: list[str]
    results: list[MomentArmResult]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        coordinates = self.coordinates

        muscles = self.muscles

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "coordinates": coordinates,
                "muscles": muscles,
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.moment_arm_result import MomentArmResult  # noqa: PLC0415

        d = dict(src_dict)
        coordinates = cast(list[str], d.pop("coordinates"))

        muscles = cast(list[str], d.pop("muscles"))

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = MomentArmResult.from_dict(results_item_data)

            results.append(results_item)

        moment_arm_response = cls(
            coordinates=coordinates,
            muscles=muscles,
            results=results,
        )

        moment_arm_response.additional_properties = d
        return moment_arm_response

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
