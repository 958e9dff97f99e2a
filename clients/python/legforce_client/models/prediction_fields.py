from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.side import Side
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_used import EmgUsed
    from ..models.per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64
    from ..models.per_side_coordinate_values import PerSideCoordinateValues
    from ..models.per_side_joint_forces import PerSideJointForces
    from ..models.per_side_seat_reactions import PerSideSeatReactions
    from ..models.solver_info import SolverInfo


T = TypeVar("T", bound="PredictionFields")


@_attrs_define
class PredictionFields:
    """The parts of a [`Prediction`] that `fields` named, each as in the full answer
    (muscle columns as arrays); the parts not named are absent.

        Attributes:
            emg (EmgUsed | None | Unset):
            joint_moments_nm (None | PerSideCoordinateValues | Unset):
            joint_reactions_n (None | PerSideJointForces | Unset):
            max_activation (float | None | Unset):
            muscles_activation (list[float] | None | Unset): Force over strength, one per muscle.
            muscles_force_n (list[float] | None | Unset): N, one per muscle.
            muscles_name (list[str] | None | Unset): Table A1 names, one per muscle of the full answer.
            muscles_side (list[Side] | None | Unset):
            seat_reactions_n (None | PerSideSeatReactions | Unset):
            solver (None | SolverInfo | Unset):
            supports_nm (None | PerSideBTreeMapStringF64 | Unset):
            within_strength (bool | None | Unset):
    """

    emg: EmgUsed | None | Unset = UNSET
    joint_moments_nm: None | PerSideCoordinateValues | Unset = UNSET
    joint_reactions_n: None | PerSideJointForces | Unset = UNSET
    max_activation: float | None | Unset = UNSET
    muscles_activation: list[float] | None | Unset = UNSET
    muscles_force_n: list[float] | None | Unset = UNSET
    muscles_name: list[str] | None | Unset = UNSET
    muscles_side: list[Side] | None | Unset = UNSET
    seat_reactions_n: None | PerSideSeatReactions | Unset = UNSET
    solver: None | SolverInfo | Unset = UNSET
    supports_nm: None | PerSideBTreeMapStringF64 | Unset = UNSET
    within_strength: bool | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.emg_used import EmgUsed  # noqa: PLC0415
        from ..models.per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64  # noqa: PLC0415
        from ..models.per_side_coordinate_values import PerSideCoordinateValues  # noqa: PLC0415
        from ..models.per_side_joint_forces import PerSideJointForces  # noqa: PLC0415
        from ..models.per_side_seat_reactions import PerSideSeatReactions  # noqa: PLC0415
        from ..models.solver_info import SolverInfo  # noqa: PLC0415

        emg: dict[str, Any] | None | Unset
        if isinstance(self.emg, Unset):
            emg = UNSET
        elif isinstance(self.emg, EmgUsed):
            emg = self.emg.to_dict()
        else:
            emg = self.emg

        joint_moments_nm: dict[str, Any] | None | Unset
        if isinstance(self.joint_moments_nm, Unset):
            joint_moments_nm = UNSET
        elif isinstance(self.joint_moments_nm, PerSideCoordinateValues):
            joint_moments_nm = self.joint_moments_nm.to_dict()
        else:
            joint_moments_nm = self.joint_moments_nm

        joint_reactions_n: dict[str, Any] | None | Unset
        if isinstance(self.joint_reactions_n, Unset):
            joint_reactions_n = UNSET
        elif isinstance(self.joint_reactions_n, PerSideJointForces):
            joint_reactions_n = self.joint_reactions_n.to_dict()
        else:
            joint_reactions_n = self.joint_reactions_n

        max_activation: float | None | Unset
        if isinstance(self.max_activation, Unset):
            max_activation = UNSET
        else:
            max_activation = self.max_activation

        muscles_activation: list[float] | None | Unset
        if isinstance(self.muscles_activation, Unset):
            muscles_activation = UNSET
        elif isinstance(self.muscles_activation, list):
            muscles_activation = self.muscles_activation

        else:
            muscles_activation = self.muscles_activation

        muscles_force_n: list[float] | None | Unset
        if isinstance(self.muscles_force_n, Unset):
            muscles_force_n = UNSET
        elif isinstance(self.muscles_force_n, list):
            muscles_force_n = self.muscles_force_n

        else:
            muscles_force_n = self.muscles_force_n

        muscles_name: list[str] | None | Unset
        if isinstance(self.muscles_name, Unset):
            muscles_name = UNSET
        elif isinstance(self.muscles_name, list):
            muscles_name = self.muscles_name

        else:
            muscles_name = self.muscles_name

        muscles_side: list[str] | None | Unset
        if isinstance(self.muscles_side, Unset):
            muscles_side = UNSET
        elif isinstance(self.muscles_side, list):
            muscles_side = []
            for muscles_side_type_0_item_data in self.muscles_side:
                muscles_side_type_0_item = muscles_side_type_0_item_data.value
                muscles_side.append(muscles_side_type_0_item)

        else:
            muscles_side = self.muscles_side

        seat_reactions_n: dict[str, Any] | None | Unset
        if isinstance(self.seat_reactions_n, Unset):
            seat_reactions_n = UNSET
        elif isinstance(self.seat_reactions_n, PerSideSeatReactions):
            seat_reactions_n = self.seat_reactions_n.to_dict()
        else:
            seat_reactions_n = self.seat_reactions_n

        solver: dict[str, Any] | None | Unset
        if isinstance(self.solver, Unset):
            solver = UNSET
        elif isinstance(self.solver, SolverInfo):
            solver = self.solver.to_dict()
        else:
            solver = self.solver

        supports_nm: dict[str, Any] | None | Unset
        if isinstance(self.supports_nm, Unset):
            supports_nm = UNSET
        elif isinstance(self.supports_nm, PerSideBTreeMapStringF64):
            supports_nm = self.supports_nm.to_dict()
        else:
            supports_nm = self.supports_nm

        within_strength: bool | None | Unset
        if isinstance(self.within_strength, Unset):
            within_strength = UNSET
        else:
            within_strength = self.within_strength

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if emg is not UNSET:
            field_dict["emg"] = emg
        if joint_moments_nm is not UNSET:
            field_dict["joint_moments_Nm"] = joint_moments_nm
        if joint_reactions_n is not UNSET:
            field_dict["joint_reactions_N"] = joint_reactions_n
        if max_activation is not UNSET:
            field_dict["max_activation"] = max_activation
        if muscles_activation is not UNSET:
            field_dict["muscles.activation"] = muscles_activation
        if muscles_force_n is not UNSET:
            field_dict["muscles.force_N"] = muscles_force_n
        if muscles_name is not UNSET:
            field_dict["muscles.name"] = muscles_name
        if muscles_side is not UNSET:
            field_dict["muscles.side"] = muscles_side
        if seat_reactions_n is not UNSET:
            field_dict["seat_reactions_N"] = seat_reactions_n
        if solver is not UNSET:
            field_dict["solver"] = solver
        if supports_nm is not UNSET:
            field_dict["supports_Nm"] = supports_nm
        if within_strength is not UNSET:
            field_dict["within_strength"] = within_strength

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_used import EmgUsed  # noqa: PLC0415
        from ..models.per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64  # noqa: PLC0415
        from ..models.per_side_coordinate_values import PerSideCoordinateValues  # noqa: PLC0415
        from ..models.per_side_joint_forces import PerSideJointForces  # noqa: PLC0415
        from ..models.per_side_seat_reactions import PerSideSeatReactions  # noqa: PLC0415
        from ..models.solver_info import SolverInfo  # noqa: PLC0415

        d = dict(src_dict)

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

        def _parse_joint_moments_nm(data: object) -> None | PerSideCoordinateValues | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                joint_moments_nm_type_1 = PerSideCoordinateValues.from_dict(data)

                return joint_moments_nm_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerSideCoordinateValues | Unset, data)

        joint_moments_nm = _parse_joint_moments_nm(d.pop("joint_moments_Nm", UNSET))

        def _parse_joint_reactions_n(data: object) -> None | PerSideJointForces | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                joint_reactions_n_type_1 = PerSideJointForces.from_dict(data)

                return joint_reactions_n_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerSideJointForces | Unset, data)

        joint_reactions_n = _parse_joint_reactions_n(d.pop("joint_reactions_N", UNSET))

        def _parse_max_activation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_activation = _parse_max_activation(d.pop("max_activation", UNSET))

        def _parse_muscles_activation(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                muscles_activation_type_0 = cast(list[float], data)

                return muscles_activation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        muscles_activation = _parse_muscles_activation(d.pop("muscles.activation", UNSET))

        def _parse_muscles_force_n(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                muscles_force_n_type_0 = cast(list[float], data)

                return muscles_force_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        muscles_force_n = _parse_muscles_force_n(d.pop("muscles.force_N", UNSET))

        def _parse_muscles_name(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                muscles_name_type_0 = cast(list[str], data)

                return muscles_name_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        muscles_name = _parse_muscles_name(d.pop("muscles.name", UNSET))

        def _parse_muscles_side(data: object) -> list[Side] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                muscles_side_type_0 = []
                _muscles_side_type_0 = data
                for muscles_side_type_0_item_data in _muscles_side_type_0:
                    muscles_side_type_0_item = Side(muscles_side_type_0_item_data)

                    muscles_side_type_0.append(muscles_side_type_0_item)

                return muscles_side_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Side] | None | Unset, data)

        muscles_side = _parse_muscles_side(d.pop("muscles.side", UNSET))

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

        def _parse_solver(data: object) -> None | SolverInfo | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                solver_type_1 = SolverInfo.from_dict(data)

                return solver_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SolverInfo | Unset, data)

        solver = _parse_solver(d.pop("solver", UNSET))

        def _parse_supports_nm(data: object) -> None | PerSideBTreeMapStringF64 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                supports_nm_type_1 = PerSideBTreeMapStringF64.from_dict(data)

                return supports_nm_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerSideBTreeMapStringF64 | Unset, data)

        supports_nm = _parse_supports_nm(d.pop("supports_Nm", UNSET))

        def _parse_within_strength(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        within_strength = _parse_within_strength(d.pop("within_strength", UNSET))

        prediction_fields = cls(
            emg=emg,
            joint_moments_nm=joint_moments_nm,
            joint_reactions_n=joint_reactions_n,
            max_activation=max_activation,
            muscles_activation=muscles_activation,
            muscles_force_n=muscles_force_n,
            muscles_name=muscles_name,
            muscles_side=muscles_side,
            seat_reactions_n=seat_reactions_n,
            solver=solver,
            supports_nm=supports_nm,
            within_strength=within_strength,
        )

        return prediction_fields
