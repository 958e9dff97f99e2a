from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.moment_arm_result_length_m import MomentArmResultLengthM
    from ..models.moment_arm_result_moment_arm_m import MomentArmResultMomentArmM


T = TypeVar("T", bound="MomentArmResult")


@_attrs_define
class MomentArmResult:
    """One posture's geometry, muscles in Table A1 order.

    Attributes:
        length_m (MomentArmResultLengthM): Per muscle: the muscle-tendon path length, m.
        moment_arm_m (MomentArmResultMomentArmM): Per muscle, per coordinate: the moment arm, m.
    """

    length_m: MomentArmResultLengthM
    moment_arm_m: MomentArmResultMomentArmM
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        length_m = self.length_m.to_dict()

        moment_arm_m = self.moment_arm_m.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "length_m": length_m,
                "moment_arm_m": moment_arm_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.moment_arm_result_length_m import MomentArmResultLengthM  # noqa: PLC0415
        from ..models.moment_arm_result_moment_arm_m import MomentArmResultMomentArmM  # noqa: PLC0415

        d = dict(src_dict)
        length_m = MomentArmResultLengthM.from_dict(d.pop("length_m"))

        moment_arm_m = MomentArmResultMomentArmM.from_dict(d.pop("moment_arm_m"))

        moment_arm_result = cls(
            length_m=length_m,
            moment_arm_m=moment_arm_m,
        )

        moment_arm_result.additional_properties = d
        return moment_arm_result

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
