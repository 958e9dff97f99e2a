from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Population")


@_attrs_define
class Population:
    """The population the curves are read for; absent fields take the study's values.

    Attributes:
        femur_area_mm2 (float | Unset): Cross-sectional area of the femoral mid-shaft, mm^2 (default 467.26, a midsize
            male; 100 to 2000). Example: 467.26.
        hip_abduction_deg (float | Unset): Hip abduction angle of the FE model, degrees (default 0; -50 to 50). Example:
            0.0.
        hip_flexion_deg (float | Unset): Hip flexion angle of the FE model, degrees (default 15, the LX FE model's; -30
            to 120). Example: 15.0.
        stature_cm (float | Unset): Stature of the target population, cm (default 178, a midsize male; 100 to 250).
            Example: 178.0.
    """

    femur_area_mm2: float | Unset = UNSET
    hip_abduction_deg: float | Unset = UNSET
    hip_flexion_deg: float | Unset = UNSET
    stature_cm: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        femur_area_mm2 = self.femur_area_mm2

        hip_abduction_deg = self.hip_abduction_deg

        hip_flexion_deg = self.hip_flexion_deg

        stature_cm = self.stature_cm

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if femur_area_mm2 is not UNSET:
            field_dict["femur_area_mm2"] = femur_area_mm2
        if hip_abduction_deg is not UNSET:
            field_dict["hip_abduction_deg"] = hip_abduction_deg
        if hip_flexion_deg is not UNSET:
            field_dict["hip_flexion_deg"] = hip_flexion_deg
        if stature_cm is not UNSET:
            field_dict["stature_cm"] = stature_cm

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        femur_area_mm2 = d.pop("femur_area_mm2", UNSET)

        hip_abduction_deg = d.pop("hip_abduction_deg", UNSET)

        hip_flexion_deg = d.pop("hip_flexion_deg", UNSET)

        stature_cm = d.pop("stature_cm", UNSET)

        population = cls(
            femur_area_mm2=femur_area_mm2,
            hip_abduction_deg=hip_abduction_deg,
            hip_flexion_deg=hip_flexion_deg,
            stature_cm=stature_cm,
        )

        return population
