from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.emg_processing_channel_max import EmgProcessingChannelMax
    from ..models.emg_source import EmgSource
    from ..models.emg_trial_result import EmgTrialResult


T = TypeVar("T", bound="EmgProcessing")


@_attrs_define
class EmgProcessing:
    """A processed EMG session (`legforce emg process`'s output, docs/emg.md).

    Attributes:
        channel_max (EmgProcessingChannelMax): Per EMG channel (all 12): the test holding its maximum (activation 1.0).
        notes (list[str]):
        sources (list[EmgSource]):
        trials (list[EmgTrialResult]):
    """

    channel_max: EmgProcessingChannelMax
    notes: list[str]
    sources: list[EmgSource]
    trials: list[EmgTrialResult]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        channel_max = self.channel_max.to_dict()

        notes = self.notes

        sources = []
        for sources_item_data in self.sources:
            sources_item = sources_item_data.to_dict()
            sources.append(sources_item)

        trials = []
        for trials_item_data in self.trials:
            trials_item = trials_item_data.to_dict()
            trials.append(trials_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "channel_max": channel_max,
                "notes": notes,
                "sources": sources,
                "trials": trials,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_processing_channel_max import EmgProcessingChannelMax  # noqa: PLC0415
        from ..models.emg_source import EmgSource  # noqa: PLC0415
        from ..models.emg_trial_result import EmgTrialResult  # noqa: PLC0415

        d = dict(src_dict)
        channel_max = EmgProcessingChannelMax.from_dict(d.pop("channel_max"))

        notes = cast(list[str], d.pop("notes"))

        sources = []
        _sources = d.pop("sources")
        for sources_item_data in _sources:
            sources_item = EmgSource.from_dict(sources_item_data)

            sources.append(sources_item)

        trials = []
        _trials = d.pop("trials")
        for trials_item_data in _trials:
            trials_item = EmgTrialResult.from_dict(trials_item_data)

            trials.append(trials_item)

        emg_processing = cls(
            channel_max=channel_max,
            notes=notes,
            sources=sources,
            trials=trials,
        )

        emg_processing.additional_properties = d
        return emg_processing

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
