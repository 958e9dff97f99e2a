from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="TunedGroupFactors")


@_attrs_define
class TunedGroupFactors:
    """The four strength factors a tuning gives, per Table 4-1 group: each multiplies the group's Table A1 strengths.

    Attributes:
        hip_abductors (float):
        hip_adductors (float):
        knee_extensors (float):
        knee_flexors (float):
    """

    hip_abductors: float
    hip_adductors: float
    knee_extensors: float
    knee_flexors: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        hip_abductors = self.hip_abductors

        hip_adductors = self.hip_adductors

        knee_extensors = self.knee_extensors

        knee_flexors = self.knee_flexors

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "hip_abductors": hip_abductors,
                "hip_adductors": hip_adductors,
                "knee_extensors": knee_extensors,
                "knee_flexors": knee_flexors,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        hip_abductors = d.pop("hip_abductors")

        hip_adductors = d.pop("hip_adductors")

        knee_extensors = d.pop("knee_extensors")

        knee_flexors = d.pop("knee_flexors")

        tuned_group_factors = cls(
            hip_abductors=hip_abductors,
            hip_adductors=hip_adductors,
            knee_extensors=knee_extensors,
            knee_flexors=knee_flexors,
        )

        tuned_group_factors.additional_properties = d
        return tuned_group_factors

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
