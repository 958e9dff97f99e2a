from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.side import Side

T = TypeVar("T", bound="SolverStage")


@_attrs_define
class SolverStage:
    """One stage of the recruitment: a Clarabel interior-point solve, or a certified fast
    path: the simplex of the min/max level LP (`minmax-simplex`) or the dual path of the
    min-norm stage (`min-norm-dual`).

        Attributes:
            iterations (int): Interior-point iterations; for minmax-simplex the pivots, for min-norm-dual the Newton steps.
            name (str): e.g. minmax-simplex, minmax-lp, min-norm-dual, min-norm-soc, lex-level-2, elastic-feasibility.
            side (Side): A leg.
            status (str): Clarabel's status (e.g. Solved); for minmax-simplex and min-norm-dual `Certified`
                (the answer passed the KKT checks and stands) or `NotCertified: <why>` (Clarabel's
                minmax-lp or min-norm-soc follows).
            time_us (int): Setup plus solve time, microseconds.
    """

    iterations: int
    name: str
    side: Side
    status: str
    time_us: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        iterations = self.iterations

        name = self.name

        side = self.side.value

        status = self.status

        time_us = self.time_us

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "iterations": iterations,
                "name": name,
                "side": side,
                "status": status,
                "time_us": time_us,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        iterations = d.pop("iterations")

        name = d.pop("name")

        side = Side(d.pop("side"))

        status = d.pop("status")

        time_us = d.pop("time_us")

        solver_stage = cls(
            iterations=iterations,
            name=name,
            side=side,
            status=status,
            time_us=time_us,
        )

        solver_stage.additional_properties = d
        return solver_stage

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
