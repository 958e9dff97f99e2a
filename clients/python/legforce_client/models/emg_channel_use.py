from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="EmgChannelUse")


@_attrs_define
class EmgChannelUse:
    """One EMG channel of a request and what it did on one leg.

    Attributes:
        applied (bool): Whether the measurement entered the recruitment: every channel with
            "lower_bounds" and "track", the opposing ones with "antagonist_lower_bounds".
        channel (str): The study channel (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX).
        demand_alignment (float): Cosine between the moments of the channel's muscles at full strength and the
            leg's demand, both off the supports' directions (-1 to 1): negative means
            their pull opposes what the muscles must produce (docs/recruitment.md).
        measured (float): The measured activation, fraction of the channel's maximum (0 to 1).
        muscles (list[str]): The model muscles (Table A1 names) the channel stands for: the map strength
            tuning uses (MG and LG: Gastrocnemius; GMED, GMAX: their three parts).
        opposes_demand (bool): demand_alignment < 0.
    """

    applied: bool
    channel: str
    demand_alignment: float
    measured: float
    muscles: list[str]
    opposes_demand: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        applied = self.applied

        channel = self.channel

        demand_alignment = self.demand_alignment

        measured = self.measured

        muscles = self.muscles

        opposes_demand = self.opposes_demand

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "applied": applied,
                "channel": channel,
                "demand_alignment": demand_alignment,
                "measured": measured,
                "muscles": muscles,
                "opposes_demand": opposes_demand,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        applied = d.pop("applied")

        channel = d.pop("channel")

        demand_alignment = d.pop("demand_alignment")

        measured = d.pop("measured")

        muscles = cast(list[str], d.pop("muscles"))

        opposes_demand = d.pop("opposes_demand")

        emg_channel_use = cls(
            applied=applied,
            channel=channel,
            demand_alignment=demand_alignment,
            measured=measured,
            muscles=muscles,
            opposes_demand=opposes_demand,
        )

        emg_channel_use.additional_properties = d
        return emg_channel_use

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
