from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_bound_relaxed import EmgBoundRelaxed
    from ..models.emg_channel_use import EmgChannelUse
    from ..models.emg_track import EmgTrack


T = TypeVar("T", bound="PerSideEmgLegLeft")


@_attrs_define
class PerSideEmgLegLeft:
    """What the measured activations did on one leg.

    Attributes:
        channels (list[EmgChannelUse]): Each channel given, its muscles, its role and whether it was applied.
        relaxed (list[EmgBoundRelaxed]): The bounds lowered by 1e-6 or more (empty: every bound applied holds within
            1e-6 of its measurement; smaller lowerings are the solver's tolerances, e.g. a
            bound of exactly 1 held at 1 - 1.1e-7 within strength).
        total_relaxation (float): The sum of all lowerings, listed or not, activation (the least total violation).
        level_without_emg (float | None | Unset): With bounds: the min/max level of the leg without the measured bounds.
        relaxation_cap (float | None | Unset): With bounds: the level the bounds may not push the activations beyond,
            max(1, level_without_emg); above it bounds are relaxed.
        track (EmgTrack | None | Unset):
    """

    channels: list[EmgChannelUse]
    relaxed: list[EmgBoundRelaxed]
    total_relaxation: float
    level_without_emg: float | None | Unset = UNSET
    relaxation_cap: float | None | Unset = UNSET
    track: EmgTrack | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.emg_track import EmgTrack  # noqa: PLC0415

        channels = []
        for channels_item_data in self.channels:
            channels_item = channels_item_data.to_dict()
            channels.append(channels_item)

        relaxed = []
        for relaxed_item_data in self.relaxed:
            relaxed_item = relaxed_item_data.to_dict()
            relaxed.append(relaxed_item)

        total_relaxation = self.total_relaxation

        level_without_emg: float | None | Unset
        if isinstance(self.level_without_emg, Unset):
            level_without_emg = UNSET
        else:
            level_without_emg = self.level_without_emg

        relaxation_cap: float | None | Unset
        if isinstance(self.relaxation_cap, Unset):
            relaxation_cap = UNSET
        else:
            relaxation_cap = self.relaxation_cap

        track: dict[str, Any] | None | Unset
        if isinstance(self.track, Unset):
            track = UNSET
        elif isinstance(self.track, EmgTrack):
            track = self.track.to_dict()
        else:
            track = self.track

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "channels": channels,
                "relaxed": relaxed,
                "total_relaxation": total_relaxation,
            }
        )
        if level_without_emg is not UNSET:
            field_dict["level_without_emg"] = level_without_emg
        if relaxation_cap is not UNSET:
            field_dict["relaxation_cap"] = relaxation_cap
        if track is not UNSET:
            field_dict["track"] = track

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_bound_relaxed import EmgBoundRelaxed  # noqa: PLC0415
        from ..models.emg_channel_use import EmgChannelUse  # noqa: PLC0415
        from ..models.emg_track import EmgTrack  # noqa: PLC0415

        d = dict(src_dict)
        channels = []
        _channels = d.pop("channels")
        for channels_item_data in _channels:
            channels_item = EmgChannelUse.from_dict(channels_item_data)

            channels.append(channels_item)

        relaxed = []
        _relaxed = d.pop("relaxed")
        for relaxed_item_data in _relaxed:
            relaxed_item = EmgBoundRelaxed.from_dict(relaxed_item_data)

            relaxed.append(relaxed_item)

        total_relaxation = d.pop("total_relaxation")

        def _parse_level_without_emg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        level_without_emg = _parse_level_without_emg(d.pop("level_without_emg", UNSET))

        def _parse_relaxation_cap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        relaxation_cap = _parse_relaxation_cap(d.pop("relaxation_cap", UNSET))

        def _parse_track(data: object) -> EmgTrack | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                track_type_1 = EmgTrack.from_dict(data)

                return track_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EmgTrack | None | Unset, data)

        track = _parse_track(d.pop("track", UNSET))

        per_side_emg_leg_left = cls(
            channels=channels,
            relaxed=relaxed,
            total_relaxation=total_relaxation,
            level_without_emg=level_without_emg,
            relaxation_cap=relaxation_cap,
            track=track,
        )

        per_side_emg_leg_left.additional_properties = d
        return per_side_emg_leg_left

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
