from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.segment_lengths import SegmentLengths


T = TypeVar("T", bound="ScaledSubject")


@_attrs_define
class ScaledSubject:
    """The subject the model was scaled to.

    Attributes:
        mass_kg (float):
        segment_lengths_m (SegmentLengths): Hip-joint-centre to hip-joint-centre, hip to knee centre (at knee_angle 0),
            knee to ankle centre; metres.
        stature_cm (float):
    """

    mass_kg: float
    segment_lengths_m: SegmentLengths
    stature_cm: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        mass_kg = self.mass_kg

        segment_lengths_m = self.segment_lengths_m.to_dict()

        stature_cm = self.stature_cm

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "mass_kg": mass_kg,
                "segment_lengths_m": segment_lengths_m,
                "stature_cm": stature_cm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.segment_lengths import SegmentLengths  # noqa: PLC0415

        d = dict(src_dict)
        mass_kg = d.pop("mass_kg")

        segment_lengths_m = SegmentLengths.from_dict(d.pop("segment_lengths_m"))

        stature_cm = d.pop("stature_cm")

        scaled_subject = cls(
            mass_kg=mass_kg,
            segment_lengths_m=segment_lengths_m,
            stature_cm=stature_cm,
        )

        scaled_subject.additional_properties = d
        return scaled_subject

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
