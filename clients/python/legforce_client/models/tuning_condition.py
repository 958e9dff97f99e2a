from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pedal import Pedal
    from ..models.seed_posture import SeedPosture
    from ..models.tuning_condition_emg_type_0 import TuningConditionEmgType0


T = TypeVar("T", bound="TuningCondition")


@_attrs_define
class TuningCondition:
    """One braking/bracing condition of the subject: what its simulation needs.

    Attributes:
        pedal (Pedal): Footplate loads as the study reports them (Appendix C): what the subject
            exerts on the plate, X forward and Y down, N, and the torque about the
            plate's Z axis at the foot centre, N m. Both forces are non-negative in this
            convention (a subject pushes the plate; the study measured no pull), the
            torque may have either sign. Two-foot bracing values are the plate totals.
        posture (SeedPosture): A posture in the study's ("seed") convention, degrees as the study prints
            them (Appendix C, Table 4-3): the hip angle between thigh and torso line,
            the hip abduction angle, the included knee angle (180 = straight) and the
            included ankle angle. Ranges are the model's coordinate ranges mapped
            through the relations above (GET /v1/model).
        test (str): A condition name, `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`. Example:
            one_foot_braking_max_90.
        emg (None | TuningConditionEmgType0 | Unset): Measured activation per EMG channel (not used by the tuning).
        knee_target_deg (float | None | Unset):
        level (None | str | Unset):
        source (None | str | Unset):
        task (None | str | Unset):
    """

    pedal: Pedal
    posture: SeedPosture
    test: str
    emg: None | TuningConditionEmgType0 | Unset = UNSET
    knee_target_deg: float | None | Unset = UNSET
    level: None | str | Unset = UNSET
    source: None | str | Unset = UNSET
    task: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.tuning_condition_emg_type_0 import TuningConditionEmgType0  # noqa: PLC0415

        pedal = self.pedal.to_dict()

        posture = self.posture.to_dict()

        test = self.test

        emg: dict[str, Any] | None | Unset
        if isinstance(self.emg, Unset):
            emg = UNSET
        elif isinstance(self.emg, TuningConditionEmgType0):
            emg = self.emg.to_dict()
        else:
            emg = self.emg

        knee_target_deg: float | None | Unset
        if isinstance(self.knee_target_deg, Unset):
            knee_target_deg = UNSET
        else:
            knee_target_deg = self.knee_target_deg

        level: None | str | Unset
        if isinstance(self.level, Unset):
            level = UNSET
        else:
            level = self.level

        source: None | str | Unset
        if isinstance(self.source, Unset):
            source = UNSET
        else:
            source = self.source

        task: None | str | Unset
        if isinstance(self.task, Unset):
            task = UNSET
        else:
            task = self.task

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pedal": pedal,
                "posture": posture,
                "test": test,
            }
        )
        if emg is not UNSET:
            field_dict["emg"] = emg
        if knee_target_deg is not UNSET:
            field_dict["knee_target_deg"] = knee_target_deg
        if level is not UNSET:
            field_dict["level"] = level
        if source is not UNSET:
            field_dict["source"] = source
        if task is not UNSET:
            field_dict["task"] = task

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pedal import Pedal  # noqa: PLC0415
        from ..models.seed_posture import SeedPosture  # noqa: PLC0415
        from ..models.tuning_condition_emg_type_0 import TuningConditionEmgType0  # noqa: PLC0415

        d = dict(src_dict)
        pedal = Pedal.from_dict(d.pop("pedal"))

        posture = SeedPosture.from_dict(d.pop("posture"))

        test = d.pop("test")

        def _parse_emg(data: object) -> None | TuningConditionEmgType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                emg_type_0 = TuningConditionEmgType0.from_dict(data)

                return emg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TuningConditionEmgType0 | Unset, data)

        emg = _parse_emg(d.pop("emg", UNSET))

        def _parse_knee_target_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_target_deg = _parse_knee_target_deg(d.pop("knee_target_deg", UNSET))

        def _parse_level(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        level = _parse_level(d.pop("level", UNSET))

        def _parse_source(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        source = _parse_source(d.pop("source", UNSET))

        def _parse_task(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        task = _parse_task(d.pop("task", UNSET))

        tuning_condition = cls(
            pedal=pedal,
            posture=posture,
            test=test,
            emg=emg,
            knee_target_deg=knee_target_deg,
            level=level,
            source=source,
            task=task,
        )

        return tuning_condition
