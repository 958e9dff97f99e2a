from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.criterion_name import CriterionName
from ..models.task import Task
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_used import EmgUsed
    from ..models.muscle_force import MuscleForce
    from ..models.per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64
    from ..models.per_side_coordinate_values import PerSideCoordinateValues
    from ..models.per_side_joint_forces import PerSideJointForces
    from ..models.per_side_model_posture import PerSideModelPosture
    from ..models.per_side_plate_reactions import PerSidePlateReactions
    from ..models.per_side_seat_reactions import PerSideSeatReactions
    from ..models.profile_used import ProfileUsed
    from ..models.scaled_subject import ScaledSubject
    from ..models.solver_info import SolverInfo


T = TypeVar("T", bound="Prediction")


@_attrs_define
class Prediction:
    """A prediction: the muscle forces of each leg solved, the joint loads, and how the solve went.

    Attributes:
        criterion (CriterionName): The recruitment criterion: min/max (the study's), min/max lexicographic
            (min/max repeated on the muscles below the top level), or the sum of
            activations to the `power` (2 or 3).
        joint_moments_nm (PerSideCoordinateValues): A value per leg; a leg not solved is left out.
        joint_reactions_n (PerSideJointForces): A value per leg; a leg not solved is left out.
        max_activation (float): The largest muscle activation (the min/max criterion's level), dimensionless.
        model_posture_deg (PerSideModelPosture): A value per leg; a leg not solved is left out.
        muscle_joint_forces_n (PerSideJointForces): A value per leg; a leg not solved is left out.
        muscles (list[MuscleForce]): 35 per leg solved, in Table A1 order, right leg first.
        solver (SolverInfo):
        supports_nm (PerSideBTreeMapStringF64): A value per leg; a leg not solved is left out.
        within_strength (bool): Whether every muscle stays within its strength (max_activation <= 1, to 1e-6):
            false means the strengths given cannot produce the loads in this posture.
        emg (EmgUsed | None | Unset):
        plate_reactions (None | PerSidePlateReactions | Unset):
        power (int | None | Unset): The polynomial criterion's power.
        profile_used (None | ProfileUsed | Unset):
        seat_reactions_n (None | PerSideSeatReactions | Unset):
        subject (None | ScaledSubject | Unset):
        task (None | Task | Unset):
    """

    criterion: CriterionName
    joint_moments_nm: PerSideCoordinateValues
    joint_reactions_n: PerSideJointForces
    max_activation: float
    model_posture_deg: PerSideModelPosture
    muscle_joint_forces_n: PerSideJointForces
    muscles: list[MuscleForce]
    solver: SolverInfo
    supports_nm: PerSideBTreeMapStringF64
    within_strength: bool
    emg: EmgUsed | None | Unset = UNSET
    plate_reactions: None | PerSidePlateReactions | Unset = UNSET
    power: int | None | Unset = UNSET
    profile_used: None | ProfileUsed | Unset = UNSET
    seat_reactions_n: None | PerSideSeatReactions | Unset = UNSET
    subject: None | ScaledSubject | Unset = UNSET
    task: None | Task | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.emg_used import EmgUsed  # noqa: PLC0415
        from ..models.per_side_plate_reactions import PerSidePlateReactions  # noqa: PLC0415
        from ..models.per_side_seat_reactions import PerSideSeatReactions  # noqa: PLC0415
        from ..models.profile_used import ProfileUsed  # noqa: PLC0415
        from ..models.scaled_subject import ScaledSubject  # noqa: PLC0415

        criterion = self.criterion.value

        joint_moments_nm = self.joint_moments_nm.to_dict()

        joint_reactions_n = self.joint_reactions_n.to_dict()

        max_activation = self.max_activation

        model_posture_deg = self.model_posture_deg.to_dict()

        muscle_joint_forces_n = self.muscle_joint_forces_n.to_dict()

        muscles = []
        for muscles_item_data in self.muscles:
            muscles_item = muscles_item_data.to_dict()
            muscles.append(muscles_item)

        solver = self.solver.to_dict()

        supports_nm = self.supports_nm.to_dict()

        within_strength = self.within_strength

        emg: dict[str, Any] | None | Unset
        if isinstance(self.emg, Unset):
            emg = UNSET
        elif isinstance(self.emg, EmgUsed):
            emg = self.emg.to_dict()
        else:
            emg = self.emg

        plate_reactions: dict[str, Any] | None | Unset
        if isinstance(self.plate_reactions, Unset):
            plate_reactions = UNSET
        elif isinstance(self.plate_reactions, PerSidePlateReactions):
            plate_reactions = self.plate_reactions.to_dict()
        else:
            plate_reactions = self.plate_reactions

        power: int | None | Unset
        if isinstance(self.power, Unset):
            power = UNSET
        else:
            power = self.power

        profile_used: dict[str, Any] | None | Unset
        if isinstance(self.profile_used, Unset):
            profile_used = UNSET
        elif isinstance(self.profile_used, ProfileUsed):
            profile_used = self.profile_used.to_dict()
        else:
            profile_used = self.profile_used

        seat_reactions_n: dict[str, Any] | None | Unset
        if isinstance(self.seat_reactions_n, Unset):
            seat_reactions_n = UNSET
        elif isinstance(self.seat_reactions_n, PerSideSeatReactions):
            seat_reactions_n = self.seat_reactions_n.to_dict()
        else:
            seat_reactions_n = self.seat_reactions_n

        subject: dict[str, Any] | None | Unset
        if isinstance(self.subject, Unset):
            subject = UNSET
        elif isinstance(self.subject, ScaledSubject):
            subject = self.subject.to_dict()
        else:
            subject = self.subject

        task: None | str | Unset
        if isinstance(self.task, Unset):
            task = UNSET
        elif isinstance(self.task, Task):
            task = self.task.value
        else:
            task = self.task

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "criterion": criterion,
                "joint_moments_Nm": joint_moments_nm,
                "joint_reactions_N": joint_reactions_n,
                "max_activation": max_activation,
                "model_posture_deg": model_posture_deg,
                "muscle_joint_forces_N": muscle_joint_forces_n,
                "muscles": muscles,
                "solver": solver,
                "supports_Nm": supports_nm,
                "within_strength": within_strength,
            }
        )
        if emg is not UNSET:
            field_dict["emg"] = emg
        if plate_reactions is not UNSET:
            field_dict["plate_reactions"] = plate_reactions
        if power is not UNSET:
            field_dict["power"] = power
        if profile_used is not UNSET:
            field_dict["profile_used"] = profile_used
        if seat_reactions_n is not UNSET:
            field_dict["seat_reactions_N"] = seat_reactions_n
        if subject is not UNSET:
            field_dict["subject"] = subject
        if task is not UNSET:
            field_dict["task"] = task

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_used import EmgUsed  # noqa: PLC0415
        from ..models.muscle_force import MuscleForce  # noqa: PLC0415
        from ..models.per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64  # noqa: PLC0415
        from ..models.per_side_coordinate_values import PerSideCoordinateValues  # noqa: PLC0415
        from ..models.per_side_joint_forces import PerSideJointForces  # noqa: PLC0415
        from ..models.per_side_model_posture import PerSideModelPosture  # noqa: PLC0415
        from ..models.per_side_plate_reactions import PerSidePlateReactions  # noqa: PLC0415
        from ..models.per_side_seat_reactions import PerSideSeatReactions  # noqa: PLC0415
        from ..models.profile_used import ProfileUsed  # noqa: PLC0415
        from ..models.scaled_subject import ScaledSubject  # noqa: PLC0415
        from ..models.solver_info import SolverInfo  # noqa: PLC0415

        d = dict(src_dict)
        criterion = CriterionName(d.pop("criterion"))

        joint_moments_nm = PerSideCoordinateValues.from_dict(d.pop("joint_moments_Nm"))

        joint_reactions_n = PerSideJointForces.from_dict(d.pop("joint_reactions_N"))

        max_activation = d.pop("max_activation")

        model_posture_deg = PerSideModelPosture.from_dict(d.pop("model_posture_deg"))

        muscle_joint_forces_n = PerSideJointForces.from_dict(d.pop("muscle_joint_forces_N"))

        muscles = []
        _muscles = d.pop("muscles")
        for muscles_item_data in _muscles:
            muscles_item = MuscleForce.from_dict(muscles_item_data)

            muscles.append(muscles_item)

        solver = SolverInfo.from_dict(d.pop("solver"))

        supports_nm = PerSideBTreeMapStringF64.from_dict(d.pop("supports_Nm"))

        within_strength = d.pop("within_strength")

        def _parse_emg(data: object) -> EmgUsed | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                emg_type_1 = EmgUsed.from_dict(data)

                return emg_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EmgUsed | None | Unset, data)

        emg = _parse_emg(d.pop("emg", UNSET))

        def _parse_plate_reactions(data: object) -> None | PerSidePlateReactions | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                plate_reactions_type_1 = PerSidePlateReactions.from_dict(data)

                return plate_reactions_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerSidePlateReactions | Unset, data)

        plate_reactions = _parse_plate_reactions(d.pop("plate_reactions", UNSET))

        def _parse_power(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        power = _parse_power(d.pop("power", UNSET))

        def _parse_profile_used(data: object) -> None | ProfileUsed | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                profile_used_type_1 = ProfileUsed.from_dict(data)

                return profile_used_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ProfileUsed | Unset, data)

        profile_used = _parse_profile_used(d.pop("profile_used", UNSET))

        def _parse_seat_reactions_n(data: object) -> None | PerSideSeatReactions | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                seat_reactions_n_type_1 = PerSideSeatReactions.from_dict(data)

                return seat_reactions_n_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerSideSeatReactions | Unset, data)

        seat_reactions_n = _parse_seat_reactions_n(d.pop("seat_reactions_N", UNSET))

        def _parse_subject(data: object) -> None | ScaledSubject | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                subject_type_1 = ScaledSubject.from_dict(data)

                return subject_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ScaledSubject | Unset, data)

        subject = _parse_subject(d.pop("subject", UNSET))

        def _parse_task(data: object) -> None | Task | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                task_type_1 = Task(data)

                return task_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Task | Unset, data)

        task = _parse_task(d.pop("task", UNSET))

        prediction = cls(
            criterion=criterion,
            joint_moments_nm=joint_moments_nm,
            joint_reactions_n=joint_reactions_n,
            max_activation=max_activation,
            model_posture_deg=model_posture_deg,
            muscle_joint_forces_n=muscle_joint_forces_n,
            muscles=muscles,
            solver=solver,
            supports_nm=supports_nm,
            within_strength=within_strength,
            emg=emg,
            plate_reactions=plate_reactions,
            power=power,
            profile_used=profile_used,
            seat_reactions_n=seat_reactions_n,
            subject=subject,
            task=task,
        )

        prediction.additional_properties = d
        return prediction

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
