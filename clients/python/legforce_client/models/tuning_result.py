from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.tuned_group_factors import TunedGroupFactors
    from ..models.tuning_channel import TuningChannel


T = TypeVar("T", bound="TuningResult")


@_attrs_define
class TuningResult:
    """A tuning's answer: what `legforce tune` prints and the service stores with a profile.

    Attributes:
        channels (list[TuningChannel]):
        group_factors (TunedGroupFactors): The four strength factors a tuning gives, per Table 4-1 group: each
            multiplies the group's Table A1 strengths.
        warnings (list[str]):
    """

    channels: list[TuningChannel]
    group_factors: TunedGroupFactors
    warnings: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        channels = []
        for channels_item_data in self.channels:
            channels_item = channels_item_data.to_dict()
            channels.append(channels_item)

        group_factors = self.group_factors.to_dict()

        warnings = self.warnings

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "channels": channels,
                "group_factors": group_factors,
                "warnings": warnings,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tuned_group_factors import TunedGroupFactors  # noqa: PLC0415
        from ..models.tuning_channel import TuningChannel  # noqa: PLC0415

        d = dict(src_dict)
        channels = []
        _channels = d.pop("channels")
        for channels_item_data in _channels:
            channels_item = TuningChannel.from_dict(channels_item_data)

            channels.append(channels_item)

        group_factors = TunedGroupFactors.from_dict(d.pop("group_factors"))

        warnings = cast(list[str], d.pop("warnings"))

        tuning_result = cls(
            channels=channels,
            group_factors=group_factors,
            warnings=warnings,
        )

        tuning_result.additional_properties = d
        return tuning_result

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
