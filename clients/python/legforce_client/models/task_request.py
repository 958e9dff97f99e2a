from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.coordinate import Coordinate
from ..models.criterion_name import CriterionName
from ..models.emg_use import EmgUse
from ..models.profile_selector_type_0 import ProfileSelectorType0
from ..models.seat_model import SeatModel
from ..models.support_model import SupportModel
from ..models.task import Task
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.anthropometry import Anthropometry
    from ..models.bounds import Bounds
    from ..models.model_postures import ModelPostures
    from ..models.pedal import Pedal
    from ..models.seed_posture import SeedPosture
    from ..models.strength import Strength
    from ..models.task_request_emg_type_0 import TaskRequestEmgType0


T = TypeVar("T", bound="TaskRequest")


@_attrs_define
class TaskRequest:
    """The study's braking or bracing task in its conventions: the seed posture,
    the footplate loads as Appendix C prints them, the seat at 100 degrees.

        Attributes:
            pedal (Pedal): Footplate loads as the study reports them (Appendix C): what the subject
                exerts on the plate, X forward and Y down, N, and the torque about the
                plate's Z axis at the foot centre, N m. Both forces are non-negative in this
                convention (a subject pushes the plate; the study measured no pull), the
                torque may have either sign. Two-foot bracing values are the plate totals.
            posture (ModelPostures | SeedPosture): A posture: the study's angles (`"convention":"seed"`, one posture for
                every
                leg solved) or the model's coordinates per leg (`"convention":"model"`).
            task (Task): Braking task of a pedal condition.
            bounds (Bounds | None | Unset):
            criterion (CriterionName | Unset): The recruitment criterion: min/max (the study's), min/max lexicographic
                (min/max repeated on the muscles below the top level), or the sum of
                activations to the `power` (2 or 3).
            emg (None | TaskRequestEmgType0 | Unset): Per study EMG channel: the measured activation, a fraction of the
                channel's maximum, 0 to 1.
            emg_use (EmgUse | None | Unset):
            foot_centre_calcn_m (list[float] | None | Unset): The foot centre where the pedal load acts, in the right
                calcaneus frame, m (default [0.12, -0.01, 0]; the left foot's is its mirror image; within 0.3 m).
            gravity (bool | None | Unset): Whether the leg's weight acts (default true).
            power (int | None | Unset): With `"criterion":"polynomial"`: 2 (default) or 3.
            profile (int | None | ProfileSelectorType0 | Unset):
            seat (None | SeatModel | Unset):
            seat_friction (float | None | Unset): With the seat: Coulomb friction coefficient at the thigh (default 0; 0 to
                2).
            seat_point_fraction (float | None | Unset): With the seat: where it pushes, as a fraction of the way from the
                hip centre
                to the knee centre (default 0.5, mid-thigh; 0.1 to 1).
            seatback_deg (float | None | Unset): Seatback angle from the horizontal seat, degrees (default 100, the study's;
                60 to 150).
            session_id (int | None | Unset): Service only, with `subject_id` and `trial`: a stored session of that subject
                whose EMG for `trial` stands in for `emg`.
            strength (None | Strength | Unset):
            subject (Anthropometry | None | Unset):
            subject_id (int | None | Unset): Service only: a stored subject, whose anthropometry and strength profile
                (`profile`) stand in for `subject` and `strength`.
            supports (list[Coordinate] | None | SupportModel | Unset):
            trial (None | str | Unset): With `session_id`: the session's trial (test name, e.g. one_foot_braking_max_120).
    """

    pedal: Pedal
    posture: ModelPostures | SeedPosture
    task: Task
    bounds: Bounds | None | Unset = UNSET
    criterion: CriterionName | Unset = UNSET
    emg: None | TaskRequestEmgType0 | Unset = UNSET
    emg_use: EmgUse | None | Unset = UNSET
    foot_centre_calcn_m: list[float] | None | Unset = UNSET
    gravity: bool | None | Unset = UNSET
    power: int | None | Unset = UNSET
    profile: int | None | ProfileSelectorType0 | Unset = UNSET
    seat: None | SeatModel | Unset = UNSET
    seat_friction: float | None | Unset = UNSET
    seat_point_fraction: float | None | Unset = UNSET
    seatback_deg: float | None | Unset = UNSET
    session_id: int | None | Unset = UNSET
    strength: None | Strength | Unset = UNSET
    subject: Anthropometry | None | Unset = UNSET
    subject_id: int | None | Unset = UNSET
    supports: list[Coordinate] | None | SupportModel | Unset = UNSET
    trial: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.anthropometry import Anthropometry  # noqa: PLC0415
        from ..models.bounds import Bounds  # noqa: PLC0415
        from ..models.seed_posture import SeedPosture  # noqa: PLC0415
        from ..models.strength import Strength  # noqa: PLC0415
        from ..models.task_request_emg_type_0 import TaskRequestEmgType0  # noqa: PLC0415

        pedal = self.pedal.to_dict()

        posture: dict[str, Any]
        if isinstance(self.posture, SeedPosture):
            posture = self.posture.to_dict()
        else:
            posture = self.posture.to_dict()

        task = self.task.value

        bounds: dict[str, Any] | None | Unset
        if isinstance(self.bounds, Unset):
            bounds = UNSET
        elif isinstance(self.bounds, Bounds):
            bounds = self.bounds.to_dict()
        else:
            bounds = self.bounds

        criterion: str | Unset = UNSET
        if not isinstance(self.criterion, Unset):
            criterion = self.criterion.value

        emg: dict[str, Any] | None | Unset
        if isinstance(self.emg, Unset):
            emg = UNSET
        elif isinstance(self.emg, TaskRequestEmgType0):
            emg = self.emg.to_dict()
        else:
            emg = self.emg

        emg_use: None | str | Unset
        if isinstance(self.emg_use, Unset):
            emg_use = UNSET
        elif isinstance(self.emg_use, EmgUse):
            emg_use = self.emg_use.value
        else:
            emg_use = self.emg_use

        foot_centre_calcn_m: list[float] | None | Unset
        if isinstance(self.foot_centre_calcn_m, Unset):
            foot_centre_calcn_m = UNSET
        elif isinstance(self.foot_centre_calcn_m, list):
            foot_centre_calcn_m = self.foot_centre_calcn_m

        else:
            foot_centre_calcn_m = self.foot_centre_calcn_m

        gravity: bool | None | Unset
        if isinstance(self.gravity, Unset):
            gravity = UNSET
        else:
            gravity = self.gravity

        power: int | None | Unset
        if isinstance(self.power, Unset):
            power = UNSET
        else:
            power = self.power

        profile: int | None | str | Unset
        if isinstance(self.profile, Unset):
            profile = UNSET
        elif isinstance(self.profile, ProfileSelectorType0):
            profile = self.profile.value
        else:
            profile = self.profile

        seat: None | str | Unset
        if isinstance(self.seat, Unset):
            seat = UNSET
        elif isinstance(self.seat, SeatModel):
            seat = self.seat.value
        else:
            seat = self.seat

        seat_friction: float | None | Unset
        if isinstance(self.seat_friction, Unset):
            seat_friction = UNSET
        else:
            seat_friction = self.seat_friction

        seat_point_fraction: float | None | Unset
        if isinstance(self.seat_point_fraction, Unset):
            seat_point_fraction = UNSET
        else:
            seat_point_fraction = self.seat_point_fraction

        seatback_deg: float | None | Unset
        if isinstance(self.seatback_deg, Unset):
            seatback_deg = UNSET
        else:
            seatback_deg = self.seatback_deg

        session_id: int | None | Unset
        if isinstance(self.session_id, Unset):
            session_id = UNSET
        else:
            session_id = self.session_id

        strength: dict[str, Any] | None | Unset
        if isinstance(self.strength, Unset):
            strength = UNSET
        elif isinstance(self.strength, Strength):
            strength = self.strength.to_dict()
        else:
            strength = self.strength

        subject: dict[str, Any] | None | Unset
        if isinstance(self.subject, Unset):
            subject = UNSET
        elif isinstance(self.subject, Anthropometry):
            subject = self.subject.to_dict()
        else:
            subject = self.subject

        subject_id: int | None | Unset
        if isinstance(self.subject_id, Unset):
            subject_id = UNSET
        else:
            subject_id = self.subject_id

        supports: list[str] | None | str | Unset
        if isinstance(self.supports, Unset):
            supports = UNSET
        elif isinstance(self.supports, SupportModel):
            supports = self.supports.value
        elif isinstance(self.supports, list):
            supports = []
            for componentsschemas_task_supports_type_1_item_data in self.supports:
                componentsschemas_task_supports_type_1_item = componentsschemas_task_supports_type_1_item_data.value
                supports.append(componentsschemas_task_supports_type_1_item)

        else:
            supports = self.supports

        trial: None | str | Unset
        if isinstance(self.trial, Unset):
            trial = UNSET
        else:
            trial = self.trial

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pedal": pedal,
                "posture": posture,
                "task": task,
            }
        )
        if bounds is not UNSET:
            field_dict["bounds"] = bounds
        if criterion is not UNSET:
            field_dict["criterion"] = criterion
        if emg is not UNSET:
            field_dict["emg"] = emg
        if emg_use is not UNSET:
            field_dict["emg_use"] = emg_use
        if foot_centre_calcn_m is not UNSET:
            field_dict["foot_centre_calcn_m"] = foot_centre_calcn_m
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if power is not UNSET:
            field_dict["power"] = power
        if profile is not UNSET:
            field_dict["profile"] = profile
        if seat is not UNSET:
            field_dict["seat"] = seat
        if seat_friction is not UNSET:
            field_dict["seat_friction"] = seat_friction
        if seat_point_fraction is not UNSET:
            field_dict["seat_point_fraction"] = seat_point_fraction
        if seatback_deg is not UNSET:
            field_dict["seatback_deg"] = seatback_deg
        if session_id is not UNSET:
            field_dict["session_id"] = session_id
        if strength is not UNSET:
            field_dict["strength"] = strength
        if subject is not UNSET:
            field_dict["subject"] = subject
        if subject_id is not UNSET:
            field_dict["subject_id"] = subject_id
        if supports is not UNSET:
            field_dict["supports"] = supports
        if trial is not UNSET:
            field_dict["trial"] = trial

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.anthropometry import Anthropometry  # noqa: PLC0415
        from ..models.bounds import Bounds  # noqa: PLC0415
        from ..models.model_postures import ModelPostures  # noqa: PLC0415
        from ..models.pedal import Pedal  # noqa: PLC0415
        from ..models.seed_posture import SeedPosture  # noqa: PLC0415
        from ..models.strength import Strength  # noqa: PLC0415
        from ..models.task_request_emg_type_0 import TaskRequestEmgType0  # noqa: PLC0415

        d = dict(src_dict)
        pedal = Pedal.from_dict(d.pop("pedal"))

        def _parse_posture(data: object) -> ModelPostures | SeedPosture:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_posture_type_0 = SeedPosture.from_dict(data)

                return componentsschemas_posture_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_posture_type_1 = ModelPostures.from_dict(data)

            return componentsschemas_posture_type_1

        posture = _parse_posture(d.pop("posture"))

        task = Task(d.pop("task"))

        def _parse_bounds(data: object) -> Bounds | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bounds_type_1 = Bounds.from_dict(data)

                return bounds_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Bounds | None | Unset, data)

        bounds = _parse_bounds(d.pop("bounds", UNSET))

        _criterion = d.pop("criterion", UNSET)
        criterion: CriterionName | Unset
        if isinstance(_criterion, Unset):
            criterion = UNSET
        else:
            criterion = CriterionName(_criterion)

        def _parse_emg(data: object) -> None | TaskRequestEmgType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                emg_type_0 = TaskRequestEmgType0.from_dict(data)

                return emg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TaskRequestEmgType0 | Unset, data)

        emg = _parse_emg(d.pop("emg", UNSET))

        def _parse_emg_use(data: object) -> EmgUse | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                emg_use_type_1 = EmgUse(data)

                return emg_use_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EmgUse | None | Unset, data)

        emg_use = _parse_emg_use(d.pop("emg_use", UNSET))

        def _parse_foot_centre_calcn_m(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                foot_centre_calcn_m_type_0 = cast(list[float], data)

                return foot_centre_calcn_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        foot_centre_calcn_m = _parse_foot_centre_calcn_m(d.pop("foot_centre_calcn_m", UNSET))

        def _parse_gravity(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        gravity = _parse_gravity(d.pop("gravity", UNSET))

        def _parse_power(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        power = _parse_power(d.pop("power", UNSET))

        def _parse_profile(data: object) -> int | None | ProfileSelectorType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                componentsschemas_profile_selector_type_0 = ProfileSelectorType0(data)

                return componentsschemas_profile_selector_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(int | None | ProfileSelectorType0 | Unset, data)

        profile = _parse_profile(d.pop("profile", UNSET))

        def _parse_seat(data: object) -> None | SeatModel | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                seat_type_1 = SeatModel(data)

                return seat_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SeatModel | Unset, data)

        seat = _parse_seat(d.pop("seat", UNSET))

        def _parse_seat_friction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        seat_friction = _parse_seat_friction(d.pop("seat_friction", UNSET))

        def _parse_seat_point_fraction(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        seat_point_fraction = _parse_seat_point_fraction(d.pop("seat_point_fraction", UNSET))

        def _parse_seatback_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        seatback_deg = _parse_seatback_deg(d.pop("seatback_deg", UNSET))

        def _parse_session_id(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        session_id = _parse_session_id(d.pop("session_id", UNSET))

        def _parse_strength(data: object) -> None | Strength | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                strength_type_1 = Strength.from_dict(data)

                return strength_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Strength | Unset, data)

        strength = _parse_strength(d.pop("strength", UNSET))

        def _parse_subject(data: object) -> Anthropometry | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                subject_type_1 = Anthropometry.from_dict(data)

                return subject_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Anthropometry | None | Unset, data)

        subject = _parse_subject(d.pop("subject", UNSET))

        def _parse_subject_id(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        subject_id = _parse_subject_id(d.pop("subject_id", UNSET))

        def _parse_supports(data: object) -> list[Coordinate] | None | SupportModel | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                componentsschemas_task_supports_type_0 = SupportModel(data)

                return componentsschemas_task_supports_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_task_supports_type_1 = []
                _componentsschemas_task_supports_type_1 = data
                for componentsschemas_task_supports_type_1_item_data in _componentsschemas_task_supports_type_1:
                    componentsschemas_task_supports_type_1_item = Coordinate(
                        componentsschemas_task_supports_type_1_item_data
                    )

                    componentsschemas_task_supports_type_1.append(componentsschemas_task_supports_type_1_item)

                return componentsschemas_task_supports_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Coordinate] | None | SupportModel | Unset, data)

        supports = _parse_supports(d.pop("supports", UNSET))

        def _parse_trial(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        trial = _parse_trial(d.pop("trial", UNSET))

        task_request = cls(
            pedal=pedal,
            posture=posture,
            task=task,
            bounds=bounds,
            criterion=criterion,
            emg=emg,
            emg_use=emg_use,
            foot_centre_calcn_m=foot_centre_calcn_m,
            gravity=gravity,
            power=power,
            profile=profile,
            seat=seat,
            seat_friction=seat_friction,
            seat_point_fraction=seat_point_fraction,
            seatback_deg=seatback_deg,
            session_id=session_id,
            strength=strength,
            subject=subject,
            subject_id=subject_id,
            supports=supports,
            trial=trial,
        )

        return task_request
