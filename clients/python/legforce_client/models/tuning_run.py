from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.run_progress import RunProgress
    from ..models.run_subject_outcome import RunSubjectOutcome


T = TypeVar("T", bound="TuningRun")


@_attrs_define
class TuningRun:
    """
    Attributes:
        created_at (str):
        id (int):
        progress (RunProgress):
        status (str): running, succeeded, failed (some subject failed in this run; held subjects do not
            count) or interrupted (the process stopped mid-run).
        subjects (list[RunSubjectOutcome]):
        finished_at (None | str | Unset):
    """

    created_at: str
    id: int
    progress: RunProgress
    status: str
    subjects: list[RunSubjectOutcome]
    finished_at: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        created_at = self.created_at

        id = self.id

        progress = self.progress.to_dict()

        status = self.status

        subjects = []
        for subjects_item_data in self.subjects:
            subjects_item = subjects_item_data.to_dict()
            subjects.append(subjects_item)

        finished_at: None | str | Unset
        if isinstance(self.finished_at, Unset):
            finished_at = UNSET
        else:
            finished_at = self.finished_at

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created_at": created_at,
                "id": id,
                "progress": progress,
                "status": status,
                "subjects": subjects,
            }
        )
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.run_progress import RunProgress  # noqa: PLC0415
        from ..models.run_subject_outcome import RunSubjectOutcome  # noqa: PLC0415

        d = dict(src_dict)
        created_at = d.pop("created_at")

        id = d.pop("id")

        progress = RunProgress.from_dict(d.pop("progress"))

        status = d.pop("status")

        subjects = []
        _subjects = d.pop("subjects")
        for subjects_item_data in _subjects:
            subjects_item = RunSubjectOutcome.from_dict(subjects_item_data)

            subjects.append(subjects_item)

        def _parse_finished_at(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        finished_at = _parse_finished_at(d.pop("finished_at", UNSET))

        tuning_run = cls(
            created_at=created_at,
            id=id,
            progress=progress,
            status=status,
            subjects=subjects,
            finished_at=finished_at,
        )

        tuning_run.additional_properties = d
        return tuning_run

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
