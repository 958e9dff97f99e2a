from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="EmgRecordingDto")


@_attrs_define
class EmgRecordingDto:
    """One recording of an EMG manifest.

    Attributes:
        file (str): The file's name: a key of the upload's `files`; `.csv` or `.c3d` (any case). Example:
            mvc_knee_ext_1.csv.
        repetition (int):  Example: 1.
        test (str): An MVC test or a condition name. Example: knee_extension.
    """

    file: str
    repetition: int
    test: str

    def to_dict(self) -> dict[str, Any]:
        file = self.file

        repetition = self.repetition

        test = self.test

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "file": file,
                "repetition": repetition,
                "test": test,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        file = d.pop("file")

        repetition = d.pop("repetition")

        test = d.pop("test")

        emg_recording_dto = cls(
            file=file,
            repetition=repetition,
            test=test,
        )

        return emg_recording_dto
