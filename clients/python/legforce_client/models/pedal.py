from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Pedal")


@_attrs_define
class Pedal:
    """Footplate loads as the study reports them (Appendix C): what the subject
    exerts on the plate, X forward and Y down, N, and the torque about the
    plate's Z axis at the foot centre, N m. Both forces are non-negative in this
    convention (a subject pushes the plate; the study measured no pull), the
    torque may have either sign. Two-foot bracing values are the plate totals.

        Attributes:
            force_x_n (float): Fore-aft force on the plate, N (0 to 10000). Example: 603.1.
            force_y_n (float): Downward force on the plate, N (0 to 10000). Example: 347.6.
            torque_z_nm (float): Torque about the plate's Z axis at the foot centre, N m (-2000 to 2000). Example: 33.6.
    """

    force_x_n: float
    force_y_n: float
    torque_z_nm: float

    def to_dict(self) -> dict[str, Any]:
        force_x_n = self.force_x_n

        force_y_n = self.force_y_n

        torque_z_nm = self.torque_z_nm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "force_x_N": force_x_n,
                "force_y_N": force_y_n,
                "torque_z_Nm": torque_z_nm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force_x_n = d.pop("force_x_N")

        force_y_n = d.pop("force_y_N")

        torque_z_nm = d.pop("torque_z_Nm")

        pedal = cls(
            force_x_n=force_x_n,
            force_y_n=force_y_n,
            torque_z_nm=torque_z_nm,
        )

        return pedal
