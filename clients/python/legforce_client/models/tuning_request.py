from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.mvc_forces_given import MvcForcesGiven
    from ..models.segments_cm import SegmentsCm
    from ..models.tuning_anthropometry import TuningAnthropometry
    from ..models.tuning_condition import TuningCondition
    from ..models.tuning_options import TuningOptions
    from ..models.tuning_request_emg_max import TuningRequestEmgMax
    from ..models.tuning_request_study_type_0 import TuningRequestStudyType0


T = TypeVar("T", bound="TuningRequest")


@_attrs_define
class TuningRequest:
    """Tuning input: the shape of a `subjects/subjectNN.json` file (subjects/README.md),
    so a study subject file tunes as it is. `id`, `source`, `study`, the study's
    extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
    `emg` and `source` are accepted and not used.

        Attributes:
            anthropometry (TuningAnthropometry): The subject's body: mass and stature as [`Anthropometry`] takes them (the
                same
                rule), plus the study's other measures (Table 3-1), accepted and not used.
            emg_max (TuningRequestEmgMax): Per EMG channel (the eight of Appendix D: RF, VL, VM, AL, BFLH, BFSH, GMED,
                GMAX):
                the trial that held its maximum EMG and the activation measured there.
                A bad or missing entry leaves its channel untuned with a warning.
            mvc_forces_n (MvcForcesGiven): MVC peak forces, N, each optional.
            segments (SegmentsCm): Table 3-4: distances between joint centres, cm. Where a subject enters (a
                prediction's `subject`, moment arms, tuning) each is 0.5 to 2 times the model's
                baseline (16.7, 39.58 and 43.0 cm).
            conditions (list[TuningCondition] | Unset): The braking/bracing conditions a channel's maximum may have come
                from.
            id (None | str | Unset):
            source (None | str | Unset):
            study (None | TuningRequestStudyType0 | Unset): The study's own results for the subject (a subjects/ file
                carries them; not used).
            tuning (None | TuningOptions | Unset):
    """

    anthropometry: TuningAnthropometry
    emg_max: TuningRequestEmgMax
    mvc_forces_n: MvcForcesGiven
    segments: SegmentsCm
    conditions: list[TuningCondition] | Unset = UNSET
    id: None | str | Unset = UNSET
    source: None | str | Unset = UNSET
    study: None | TuningRequestStudyType0 | Unset = UNSET
    tuning: None | TuningOptions | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.tuning_options import TuningOptions  # noqa: PLC0415
        from ..models.tuning_request_study_type_0 import TuningRequestStudyType0  # noqa: PLC0415

        anthropometry = self.anthropometry.to_dict()

        emg_max = self.emg_max.to_dict()

        mvc_forces_n = self.mvc_forces_n.to_dict()

        segments = self.segments.to_dict()

        conditions: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.conditions, Unset):
            conditions = []
            for conditions_item_data in self.conditions:
                conditions_item = conditions_item_data.to_dict()
                conditions.append(conditions_item)

        id: None | str | Unset
        if isinstance(self.id, Unset):
            id = UNSET
        else:
            id = self.id

        source: None | str | Unset
        if isinstance(self.source, Unset):
            source = UNSET
        else:
            source = self.source

        study: dict[str, Any] | None | Unset
        if isinstance(self.study, Unset):
            study = UNSET
        elif isinstance(self.study, TuningRequestStudyType0):
            study = self.study.to_dict()
        else:
            study = self.study

        tuning: dict[str, Any] | None | Unset
        if isinstance(self.tuning, Unset):
            tuning = UNSET
        elif isinstance(self.tuning, TuningOptions):
            tuning = self.tuning.to_dict()
        else:
            tuning = self.tuning

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "anthropometry": anthropometry,
                "emg_max": emg_max,
                "mvc_forces_N": mvc_forces_n,
                "segments": segments,
            }
        )
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
        if id is not UNSET:
            field_dict["id"] = id
        if source is not UNSET:
            field_dict["source"] = source
        if study is not UNSET:
            field_dict["study"] = study
        if tuning is not UNSET:
            field_dict["tuning"] = tuning

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.mvc_forces_given import MvcForcesGiven  # noqa: PLC0415
        from ..models.segments_cm import SegmentsCm  # noqa: PLC0415
        from ..models.tuning_anthropometry import TuningAnthropometry  # noqa: PLC0415
        from ..models.tuning_condition import TuningCondition  # noqa: PLC0415
        from ..models.tuning_options import TuningOptions  # noqa: PLC0415
        from ..models.tuning_request_emg_max import TuningRequestEmgMax  # noqa: PLC0415
        from ..models.tuning_request_study_type_0 import TuningRequestStudyType0  # noqa: PLC0415

        d = dict(src_dict)
        anthropometry = TuningAnthropometry.from_dict(d.pop("anthropometry"))

        emg_max = TuningRequestEmgMax.from_dict(d.pop("emg_max"))

        mvc_forces_n = MvcForcesGiven.from_dict(d.pop("mvc_forces_N"))

        segments = SegmentsCm.from_dict(d.pop("segments"))

        _conditions = d.pop("conditions", UNSET)
        conditions: list[TuningCondition] | Unset = UNSET
        if _conditions is not UNSET:
            conditions = []
            for conditions_item_data in _conditions:
                conditions_item = TuningCondition.from_dict(conditions_item_data)

                conditions.append(conditions_item)

        def _parse_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        id = _parse_id(d.pop("id", UNSET))

        def _parse_source(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        source = _parse_source(d.pop("source", UNSET))

        def _parse_study(data: object) -> None | TuningRequestStudyType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                study_type_0 = TuningRequestStudyType0.from_dict(data)

                return study_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TuningRequestStudyType0 | Unset, data)

        study = _parse_study(d.pop("study", UNSET))

        def _parse_tuning(data: object) -> None | TuningOptions | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tuning_type_1 = TuningOptions.from_dict(data)

                return tuning_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TuningOptions | Unset, data)

        tuning = _parse_tuning(d.pop("tuning", UNSET))

        tuning_request = cls(
            anthropometry=anthropometry,
            emg_max=emg_max,
            mvc_forces_n=mvc_forces_n,
            segments=segments,
            conditions=conditions,
            id=id,
            source=source,
            study=study,
            tuning=tuning,
        )

        return tuning_request
