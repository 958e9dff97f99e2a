from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="EmgTrack")


@_attrs_define
class EmgTrack:
    """The `"track"` stage.

    Attributes:
        cap (float): The activation cap held: level_minmax x slack (plus 1e-7 relative, 1e-8 absolute).
        distance (float): Euclidean distance between the tracked muscles' predicted and measured activations.
        level_minmax (float): The min/max level without tracking, dimensionless.
        slack (float): The factor the tracked answer may raise the level by (1.05).
    """

    cap: float
    distance: float
    level_minmax: float
    slack: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cap = self.cap

        distance = self.distance

        level_minmax = self.level_minmax

        slack = self.slack

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cap": cap,
                "distance": distance,
                "level_minmax": level_minmax,
                "slack": slack,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cap = d.pop("cap")

        distance = d.pop("distance")

        level_minmax = d.pop("level_minmax")

        slack = d.pop("slack")

        emg_track = cls(
            cap=cap,
            distance=distance,
            level_minmax=level_minmax,
            slack=slack,
        )

        emg_track.additional_properties = d
        return emg_track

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
