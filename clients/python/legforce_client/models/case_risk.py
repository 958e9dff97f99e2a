from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.force_risk import ForceRisk
    from ..models.moment_risk import MomentRisk


T = TypeVar("T", bound="CaseRisk")


@_attrs_define
class CaseRisk:
    """
    Attributes:
        femur (MomentRisk | None | Unset):
        hip (ForceRisk | None | Unset):
        id (None | str | Unset):
        knee (ForceRisk | None | Unset):
    """

    femur: MomentRisk | None | Unset = UNSET
    hip: ForceRisk | None | Unset = UNSET
    id: None | str | Unset = UNSET
    knee: ForceRisk | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.force_risk import ForceRisk  # noqa: PLC0415
        from ..models.moment_risk import MomentRisk  # noqa: PLC0415

        femur: dict[str, Any] | None | Unset
        if isinstance(self.femur, Unset):
            femur = UNSET
        elif isinstance(self.femur, MomentRisk):
            femur = self.femur.to_dict()
        else:
            femur = self.femur

        hip: dict[str, Any] | None | Unset
        if isinstance(self.hip, Unset):
            hip = UNSET
        elif isinstance(self.hip, ForceRisk):
            hip = self.hip.to_dict()
        else:
            hip = self.hip

        id: None | str | Unset
        if isinstance(self.id, Unset):
            id = UNSET
        else:
            id = self.id

        knee: dict[str, Any] | None | Unset
        if isinstance(self.knee, Unset):
            knee = UNSET
        elif isinstance(self.knee, ForceRisk):
            knee = self.knee.to_dict()
        else:
            knee = self.knee

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if femur is not UNSET:
            field_dict["femur"] = femur
        if hip is not UNSET:
            field_dict["hip"] = hip
        if id is not UNSET:
            field_dict["id"] = id
        if knee is not UNSET:
            field_dict["knee"] = knee

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.force_risk import ForceRisk  # noqa: PLC0415
        from ..models.moment_risk import MomentRisk  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_femur(data: object) -> MomentRisk | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                femur_type_1 = MomentRisk.from_dict(data)

                return femur_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MomentRisk | None | Unset, data)

        femur = _parse_femur(d.pop("femur", UNSET))

        def _parse_hip(data: object) -> ForceRisk | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hip_type_1 = ForceRisk.from_dict(data)

                return hip_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ForceRisk | None | Unset, data)

        hip = _parse_hip(d.pop("hip", UNSET))

        def _parse_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        id = _parse_id(d.pop("id", UNSET))

        def _parse_knee(data: object) -> ForceRisk | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                knee_type_1 = ForceRisk.from_dict(data)

                return knee_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ForceRisk | None | Unset, data)

        knee = _parse_knee(d.pop("knee", UNSET))

        case_risk = cls(
            femur=femur,
            hip=hip,
            id=id,
            knee=knee,
        )

        case_risk.additional_properties = d
        return case_risk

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
