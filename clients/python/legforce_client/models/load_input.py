from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.load_body import LoadBody
from ..models.side import Side
from ..types import UNSET, Unset

T = TypeVar("T", bound="LoadInput")


@_attrs_define
class LoadInput:
    """An external load on a body of one leg: a force through a point of the body
    and a moment, both in the world frame (X forward, Y up, Z to the right), the
    point in the body's own frame (OpenSim's), m.

        Attributes:
            body (LoadBody): A body of a leg that a load can act on.
            point_m (list[float]): Point of application in the body frame, m: within 1 m of the body origin.
            side (Side): A leg.
            force_n (list[float] | None | Unset): Force, world frame, N (magnitude at most 20 kN). Default zero.
            moment_nm (list[float] | None | Unset): Moment, world frame, N m (magnitude at most 5 kN m). Default zero.
    """

    body: LoadBody
    point_m: list[float]
    side: Side
    force_n: list[float] | None | Unset = UNSET
    moment_nm: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        body = self.body.value

        point_m = self.point_m

        side = self.side.value

        force_n: list[float] | None | Unset
        if isinstance(self.force_n, Unset):
            force_n = UNSET
        elif isinstance(self.force_n, list):
            force_n = self.force_n

        else:
            force_n = self.force_n

        moment_nm: list[float] | None | Unset
        if isinstance(self.moment_nm, Unset):
            moment_nm = UNSET
        elif isinstance(self.moment_nm, list):
            moment_nm = self.moment_nm

        else:
            moment_nm = self.moment_nm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "body": body,
                "point_m": point_m,
                "side": side,
            }
        )
        if force_n is not UNSET:
            field_dict["force_N"] = force_n
        if moment_nm is not UNSET:
            field_dict["moment_Nm"] = moment_nm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        body = LoadBody(d.pop("body"))

        point_m = cast(list[float], d.pop("point_m"))

        side = Side(d.pop("side"))

        def _parse_force_n(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                force_n_type_0 = cast(list[float], data)

                return force_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        force_n = _parse_force_n(d.pop("force_N", UNSET))

        def _parse_moment_nm(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                moment_nm_type_0 = cast(list[float], data)

                return moment_nm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        moment_nm = _parse_moment_nm(d.pop("moment_Nm", UNSET))

        load_input = cls(
            body=body,
            point_m=point_m,
            side=side,
            force_n=force_n,
            moment_nm=moment_nm,
        )

        return load_input
