from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PerSidePlateReactionsLeft")


@_attrs_define
class PerSidePlateReactionsLeft:
    """The free footplate reactions of the `"cartesian"` support model.

    Attributes:
        force_z_n (float): Lateral force along world Z, N.
        moment_x_nm (float): Moment about world X (fore-aft), N m.
        moment_y_nm (float): Moment about world Y (vertical), N m.
    """

    force_z_n: float
    moment_x_nm: float
    moment_y_nm: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        force_z_n = self.force_z_n

        moment_x_nm = self.moment_x_nm

        moment_y_nm = self.moment_y_nm

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "force_z_N": force_z_n,
                "moment_x_Nm": moment_x_nm,
                "moment_y_Nm": moment_y_nm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force_z_n = d.pop("force_z_N")

        moment_x_nm = d.pop("moment_x_Nm")

        moment_y_nm = d.pop("moment_y_Nm")

        per_side_plate_reactions_left = cls(
            force_z_n=force_z_n,
            moment_x_nm=moment_x_nm,
            moment_y_nm=moment_y_nm,
        )

        per_side_plate_reactions_left.additional_properties = d
        return per_side_plate_reactions_left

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
