from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_processing import EmgProcessing
    from ..models.mvc_forces import MvcForces
    from ..models.session_emg import SessionEmg
    from ..models.session_emg_max import SessionEmgMax
    from ..models.trial_dto import TrialDto


T = TypeVar("T", bound="Session")


@_attrs_define
class Session:
    """
    Attributes:
        created_at (str):
        emg (SessionEmg):
        emg_max (SessionEmgMax):
        id (int):
        mvc_forces_n (MvcForces): Table 3-5: peak force of each isometric MVC test, N (0 to 10000).
        subject_id (int):
        trials (list[TrialDto]):
        emg_processing (EmgProcessing | None | Unset):
        session_date (None | str | Unset):
    """

    created_at: str
    emg: SessionEmg
    emg_max: SessionEmgMax
    id: int
    mvc_forces_n: MvcForces
    subject_id: int
    trials: list[TrialDto]
    emg_processing: EmgProcessing | None | Unset = UNSET
    session_date: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.emg_processing import EmgProcessing  # noqa: PLC0415

        created_at = self.created_at

        emg = self.emg.to_dict()

        emg_max = self.emg_max.to_dict()

        id = self.id

        mvc_forces_n = self.mvc_forces_n.to_dict()

        subject_id = self.subject_id

        trials = []
        for trials_item_data in self.trials:
            trials_item = trials_item_data.to_dict()
            trials.append(trials_item)

        emg_processing: dict[str, Any] | None | Unset
        if isinstance(self.emg_processing, Unset):
            emg_processing = UNSET
        elif isinstance(self.emg_processing, EmgProcessing):
            emg_processing = self.emg_processing.to_dict()
        else:
            emg_processing = self.emg_processing

        session_date: None | str | Unset
        if isinstance(self.session_date, Unset):
            session_date = UNSET
        else:
            session_date = self.session_date

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created_at": created_at,
                "emg": emg,
                "emg_max": emg_max,
                "id": id,
                "mvc_forces_N": mvc_forces_n,
                "subject_id": subject_id,
                "trials": trials,
            }
        )
        if emg_processing is not UNSET:
            field_dict["emg_processing"] = emg_processing
        if session_date is not UNSET:
            field_dict["session_date"] = session_date

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_processing import EmgProcessing  # noqa: PLC0415
        from ..models.mvc_forces import MvcForces  # noqa: PLC0415
        from ..models.session_emg import SessionEmg  # noqa: PLC0415
        from ..models.session_emg_max import SessionEmgMax  # noqa: PLC0415
        from ..models.trial_dto import TrialDto  # noqa: PLC0415

        d = dict(src_dict)
        created_at = d.pop("created_at")

        emg = SessionEmg.from_dict(d.pop("emg"))

        emg_max = SessionEmgMax.from_dict(d.pop("emg_max"))

        id = d.pop("id")

        mvc_forces_n = MvcForces.from_dict(d.pop("mvc_forces_N"))

        subject_id = d.pop("subject_id")

        trials = []
        _trials = d.pop("trials")
        for trials_item_data in _trials:
            trials_item = TrialDto.from_dict(trials_item_data)

            trials.append(trials_item)

        def _parse_emg_processing(data: object) -> EmgProcessing | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                emg_processing_type_1 = EmgProcessing.from_dict(data)

                return emg_processing_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EmgProcessing | None | Unset, data)

        emg_processing = _parse_emg_processing(d.pop("emg_processing", UNSET))

        def _parse_session_date(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        session_date = _parse_session_date(d.pop("session_date", UNSET))

        session = cls(
            created_at=created_at,
            emg=emg,
            emg_max=emg_max,
            id=id,
            mvc_forces_n=mvc_forces_n,
            subject_id=subject_id,
            trials=trials,
            emg_processing=emg_processing,
            session_date=session_date,
        )

        session.additional_properties = d
        return session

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
