from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="EmgBoundRelaxed")


@_attrs_define
class EmgBoundRelaxed:
    """A measured lower bound that had to be lowered for a solution within strength.

    Attributes:
        applied_lower (float): The lower bound solved with: requested_lower - relaxed_by.
        muscle (str): Table A1 name.
        relaxed_by (float): How much it was lowered, activation (> 0).
        requested_lower (float): The lower activation bound asked for (the measurement, or the request's own bound if
            higher).
    """

    applied_lower: float
    muscle: str
    relaxed_by: float
    requested_lower: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        applied_lower = self.applied_lower

        muscle = self.muscle

        relaxed_by = self.relaxed_by

        requested_lower = self.requested_lower

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "applied_lower": applied_lower,
                "muscle": muscle,
                "relaxed_by": relaxed_by,
                "requested_lower": requested_lower,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        applied_lower = d.pop("applied_lower")

        muscle = d.pop("muscle")

        relaxed_by = d.pop("relaxed_by")

        requested_lower = d.pop("requested_lower")

        emg_bound_relaxed = cls(
            applied_lower=applied_lower,
            muscle=muscle,
            relaxed_by=relaxed_by,
            requested_lower=requested_lower,
        )

        emg_bound_relaxed.additional_properties = d
        return emg_bound_relaxed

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
