from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.mvc_forces import MvcForces
    from ..models.session_input_emg import SessionInputEmg
    from ..models.session_input_emg_max import SessionInputEmgMax
    from ..models.trial_dto import TrialDto


T = TypeVar("T", bound="SessionInput")


@_attrs_define
class SessionInput:
    """A measurement session: MVC forces, trials, EMG per trial, and each channel's maximum.

    Attributes:
        emg_max (SessionInputEmgMax): Per EMG channel: the trial with its maximum EMG (tuning needs the channels of
            Appendix D).
        mvc_forces_n (MvcForces): Table 3-5: peak force of each isometric MVC test, N (0 to 10000).
        trials (list[TrialDto]):
        emg (SessionInputEmg | Unset): Per test name (a trial's or an MVC test), per EMG channel (MG, LG, SOL, TA, RF,
            VL, VM, AL, BFLH, BFSH, GMED, GMAX): activation as a fraction of the channel's
            maximum, -0.01..1.
        session_date (datetime.date | None | Unset): Calendar date, `YYYY-MM-DD`. Example: 2026-01-31.
    """

    emg_max: SessionInputEmgMax
    mvc_forces_n: MvcForces
    trials: list[TrialDto]
    emg: SessionInputEmg | Unset = UNSET
    session_date: datetime.date | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        emg_max = self.emg_max.to_dict()

        mvc_forces_n = self.mvc_forces_n.to_dict()

        trials = []
        for trials_item_data in self.trials:
            trials_item = trials_item_data.to_dict()
            trials.append(trials_item)

        emg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.emg, Unset):
            emg = self.emg.to_dict()

        session_date: None | str | Unset
        if isinstance(self.session_date, Unset):
            session_date = UNSET
        elif isinstance(self.session_date, datetime.date):
            session_date = self.session_date.isoformat()
        else:
            session_date = self.session_date

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "emg_max": emg_max,
                "mvc_forces_N": mvc_forces_n,
                "trials": trials,
            }
        )
        if emg is not UNSET:
            field_dict["emg"] = emg
        if session_date is not UNSET:
            field_dict["session_date"] = session_date

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.mvc_forces import MvcForces  # noqa: PLC0415
        from ..models.session_input_emg import SessionInputEmg  # noqa: PLC0415
        from ..models.session_input_emg_max import SessionInputEmgMax  # noqa: PLC0415
        from ..models.trial_dto import TrialDto  # noqa: PLC0415

        d = dict(src_dict)
        emg_max = SessionInputEmgMax.from_dict(d.pop("emg_max"))

        mvc_forces_n = MvcForces.from_dict(d.pop("mvc_forces_N"))

        trials = []
        _trials = d.pop("trials")
        for trials_item_data in _trials:
            trials_item = TrialDto.from_dict(trials_item_data)

            trials.append(trials_item)

        _emg = d.pop("emg", UNSET)
        emg: SessionInputEmg | Unset
        if isinstance(_emg, Unset):
            emg = UNSET
        else:
            emg = SessionInputEmg.from_dict(_emg)

        def _parse_session_date(data: object) -> datetime.date | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                session_date_type_0 = datetime.date.fromisoformat(data)

                return session_date_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.date | None | Unset, data)

        session_date = _parse_session_date(d.pop("session_date", UNSET))

        session_input = cls(
            emg_max=emg_max,
            mvc_forces_n=mvc_forces_n,
            trials=trials,
            emg=emg,
            session_date=session_date,
        )

        return session_input
