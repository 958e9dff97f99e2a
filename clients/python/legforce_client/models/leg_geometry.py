from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.side import Side

if TYPE_CHECKING:
    from ..models.geometry_body import GeometryBody
    from ..models.geometry_muscle import GeometryMuscle


T = TypeVar("T", bound="LegGeometry")


@_attrs_define
class LegGeometry:
    """Positions in the pelvis frame (OpenSim's: x forward, y up, z to the right), m; the
    sagittal side view is (x, y).

        Attributes:
            bodies (list[GeometryBody]): Pelvis first, then the leg's bodies from hip to toes.
            muscles (list[GeometryMuscle]): The 35 muscles, Table A1 order.
            side (Side): A leg.
    """

    bodies: list[GeometryBody]
    muscles: list[GeometryMuscle]
    side: Side
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bodies = []
        for bodies_item_data in self.bodies:
            bodies_item = bodies_item_data.to_dict()
            bodies.append(bodies_item)

        muscles = []
        for muscles_item_data in self.muscles:
            muscles_item = muscles_item_data.to_dict()
            muscles.append(muscles_item)

        side = self.side.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bodies": bodies,
                "muscles": muscles,
                "side": side,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.geometry_body import GeometryBody  # noqa: PLC0415
        from ..models.geometry_muscle import GeometryMuscle  # noqa: PLC0415

        d = dict(src_dict)
        bodies = []
        _bodies = d.pop("bodies")
        for bodies_item_data in _bodies:
            bodies_item = GeometryBody.from_dict(bodies_item_data)

            bodies.append(bodies_item)

        muscles = []
        _muscles = d.pop("muscles")
        for muscles_item_data in _muscles:
            muscles_item = GeometryMuscle.from_dict(muscles_item_data)

            muscles.append(muscles_item)

        side = Side(d.pop("side"))

        leg_geometry = cls(
            bodies=bodies,
            muscles=muscles,
            side=side,
        )

        leg_geometry.additional_properties = d
        return leg_geometry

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
