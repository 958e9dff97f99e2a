from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.solver_stage import SolverStage


T = TypeVar("T", bound="SolverInfo")


@_attrs_define
class SolverInfo:
    """
    Attributes:
        geometry_time_us (int): Kinematics, lengths, moment arms and load Jacobians, microseconds.
        iterations (int):
        solve_time_us (int): Recruitment time summed over the legs, microseconds.
        stages (list[SolverStage]):
        status (str): The solver outcome: "Solved", or "SolvedWithFallback" when a stage stalled and
            a fallback answered (`notes` says which stage and what stands instead).
            Problems without a solution are errors.
        notes (list[str] | Unset): Per leg, why a fallback answered (empty when every stage solved).
    """

    geometry_time_us: int
    iterations: int
    solve_time_us: int
    stages: list[SolverStage]
    status: str
    notes: list[str] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        geometry_time_us = self.geometry_time_us

        iterations = self.iterations

        solve_time_us = self.solve_time_us

        stages = []
        for stages_item_data in self.stages:
            stages_item = stages_item_data.to_dict()
            stages.append(stages_item)

        status = self.status

        notes: list[str] | Unset = UNSET
        if not isinstance(self.notes, Unset):
            notes = self.notes

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "geometry_time_us": geometry_time_us,
                "iterations": iterations,
                "solve_time_us": solve_time_us,
                "stages": stages,
                "status": status,
            }
        )
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.solver_stage import SolverStage  # noqa: PLC0415

        d = dict(src_dict)
        geometry_time_us = d.pop("geometry_time_us")

        iterations = d.pop("iterations")

        solve_time_us = d.pop("solve_time_us")

        stages = []
        _stages = d.pop("stages")
        for stages_item_data in _stages:
            stages_item = SolverStage.from_dict(stages_item_data)

            stages.append(stages_item)

        status = d.pop("status")

        notes = cast(list[str], d.pop("notes", UNSET))

        solver_info = cls(
            geometry_time_us=geometry_time_us,
            iterations=iterations,
            solve_time_us=solve_time_us,
            stages=stages,
            status=status,
            notes=notes,
        )

        solver_info.additional_properties = d
        return solver_info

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
