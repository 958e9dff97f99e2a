from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_manifest_dto import EmgManifestDto
    from ..models.emg_upload_input_files import EmgUploadInputFiles
    from ..models.trial_dto import TrialDto


T = TypeVar("T", bound="EmgUploadInput")


@_attrs_define
class EmgUploadInput:
    """An EMG session as raw recordings: the manifest, every file it lists (base64 of the
    raw C3D or CSV bytes, keyed by the manifest's file name), and the pedal loads and
    postures of the braking/bracing conditions (not in the EMG files). Up to 64 MiB.

        Attributes:
            files (EmgUploadInputFiles): File name (as in manifest.recordings[].file) -> base64 of the raw .csv or .c3d
                bytes.
            manifest (EmgManifestDto): The EMG manifest (docs/emg.md): the session date, what each analog label is, and
                the recordings. Cross-field rules the schema does not state: each of the 12 EMG
                channel names is mapped by exactly one label, and exactly one label is `force`;
                a (test, repetition) pair appears once; the upload's `files` holds exactly the
                files the recordings name; every braking/bracing condition recorded has a trial.
            trials (list[TrialDto] | Unset): The session's trials (as in a session): one per condition recorded in the
                manifest, and optionally further conditions without EMG. A session holds at least one.
    """

    files: EmgUploadInputFiles
    manifest: EmgManifestDto
    trials: list[TrialDto] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        files = self.files.to_dict()

        manifest = self.manifest.to_dict()

        trials: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.trials, Unset):
            trials = []
            for trials_item_data in self.trials:
                trials_item = trials_item_data.to_dict()
                trials.append(trials_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "files": files,
                "manifest": manifest,
            }
        )
        if trials is not UNSET:
            field_dict["trials"] = trials

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_manifest_dto import EmgManifestDto  # noqa: PLC0415
        from ..models.emg_upload_input_files import EmgUploadInputFiles  # noqa: PLC0415
        from ..models.trial_dto import TrialDto  # noqa: PLC0415

        d = dict(src_dict)
        files = EmgUploadInputFiles.from_dict(d.pop("files"))

        manifest = EmgManifestDto.from_dict(d.pop("manifest"))

        _trials = d.pop("trials", UNSET)
        trials: list[TrialDto] | Unset = UNSET
        if _trials is not UNSET:
            trials = []
            for trials_item_data in _trials:
                trials_item = TrialDto.from_dict(trials_item_data)

                trials.append(trials_item)

        emg_upload_input = cls(
            files=files,
            manifest=manifest,
            trials=trials,
        )

        return emg_upload_input
