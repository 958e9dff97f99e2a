from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.emg_manifest_dto_channels import EmgManifestDtoChannels
    from ..models.emg_recording_dto import EmgRecordingDto


T = TypeVar("T", bound="EmgManifestDto")


@_attrs_define
class EmgManifestDto:
    """The EMG manifest (docs/emg.md): the session date, what each analog label is, and
    the recordings. Cross-field rules the schema does not state: each of the 12 EMG
    channel names is mapped by exactly one label, and exactly one label is `force`;
    a (test, repetition) pair appears once; the upload's `files` holds exactly the
    files the recordings name; every braking/bracing condition recorded has a trial.

        Attributes:
            channels (EmgManifestDtoChannels): Analog label -> EMG channel name or `force`; each of the 12 channels and
                `force` exactly once.
            recordings (list[EmgRecordingDto]):
            session_date (datetime.date):  Example: 2026-01-31.
    """

    channels: EmgManifestDtoChannels
    recordings: list[EmgRecordingDto]
    session_date: datetime.date

    def to_dict(self) -> dict[str, Any]:
        channels = self.channels.to_dict()

        recordings = []
        for recordings_item_data in self.recordings:
            recordings_item = recordings_item_data.to_dict()
            recordings.append(recordings_item)

        session_date = self.session_date.isoformat()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "channels": channels,
                "recordings": recordings,
                "session_date": session_date,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_manifest_dto_channels import EmgManifestDtoChannels  # noqa: PLC0415
        from ..models.emg_recording_dto import EmgRecordingDto  # noqa: PLC0415

        d = dict(src_dict)
        channels = EmgManifestDtoChannels.from_dict(d.pop("channels"))

        recordings = []
        _recordings = d.pop("recordings")
        for recordings_item_data in _recordings:
            recordings_item = EmgRecordingDto.from_dict(recordings_item_data)

            recordings.append(recordings_item)

        session_date = datetime.date.fromisoformat(d.pop("session_date"))

        emg_manifest_dto = cls(
            channels=channels,
            recordings=recordings,
            session_date=session_date,
        )

        return emg_manifest_dto
