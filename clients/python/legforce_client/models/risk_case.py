from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.file_source import FileSource


T = TypeVar("T", bound="RiskCase")


@_attrs_define
class RiskCase:
    """One FE case's peaks; each is optional, and a risk is given for each one present.

    Attributes:
        femur_moment (FileSource | None | Unset):
        femur_moment_nm (float | None | Unset): Peak femoral mid-shaft bending moment, N m, above 0. Example: 120.0.
        hip_force (FileSource | None | Unset):
        hip_force_k_n (float | None | Unset): Peak force at the hip (femoral head-acetabulum contact), kN, above 0.
            Example: 2.5.
        id (None | str | Unset): The caller's name for the case, echoed. Example: 6 MPa, 5 m/s, with muscle tension.
        impact_speed_m_s (float | None | Unset): Impact speed of the case, m/s (0 to 100): a label for the comparison
            mode's plot. Example: 5.0.
        impactor_stiffness (None | str | Unset): Impactor (knee bolster) stiffness of the case: a label grouping the
            comparison mode's plot. Example: 6 MPa.
        knee_force (FileSource | None | Unset):
        knee_force_k_n (float | None | Unset): Peak knee impact force (impactor-knee contact), kN, above 0. Example:
            5.0.
    """

    femur_moment: FileSource | None | Unset = UNSET
    femur_moment_nm: float | None | Unset = UNSET
    hip_force: FileSource | None | Unset = UNSET
    hip_force_k_n: float | None | Unset = UNSET
    id: None | str | Unset = UNSET
    impact_speed_m_s: float | None | Unset = UNSET
    impactor_stiffness: None | str | Unset = UNSET
    knee_force: FileSource | None | Unset = UNSET
    knee_force_k_n: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.file_source import FileSource  # noqa: PLC0415

        femur_moment: dict[str, Any] | None | Unset
        if isinstance(self.femur_moment, Unset):
            femur_moment = UNSET
        elif isinstance(self.femur_moment, FileSource):
            femur_moment = self.femur_moment.to_dict()
        else:
            femur_moment = self.femur_moment

        femur_moment_nm: float | None | Unset
        if isinstance(self.femur_moment_nm, Unset):
            femur_moment_nm = UNSET
        else:
            femur_moment_nm = self.femur_moment_nm

        hip_force: dict[str, Any] | None | Unset
        if isinstance(self.hip_force, Unset):
            hip_force = UNSET
        elif isinstance(self.hip_force, FileSource):
            hip_force = self.hip_force.to_dict()
        else:
            hip_force = self.hip_force

        hip_force_k_n: float | None | Unset
        if isinstance(self.hip_force_k_n, Unset):
            hip_force_k_n = UNSET
        else:
            hip_force_k_n = self.hip_force_k_n

        id: None | str | Unset
        if isinstance(self.id, Unset):
            id = UNSET
        else:
            id = self.id

        impact_speed_m_s: float | None | Unset
        if isinstance(self.impact_speed_m_s, Unset):
            impact_speed_m_s = UNSET
        else:
            impact_speed_m_s = self.impact_speed_m_s

        impactor_stiffness: None | str | Unset
        if isinstance(self.impactor_stiffness, Unset):
            impactor_stiffness = UNSET
        else:
            impactor_stiffness = self.impactor_stiffness

        knee_force: dict[str, Any] | None | Unset
        if isinstance(self.knee_force, Unset):
            knee_force = UNSET
        elif isinstance(self.knee_force, FileSource):
            knee_force = self.knee_force.to_dict()
        else:
            knee_force = self.knee_force

        knee_force_k_n: float | None | Unset
        if isinstance(self.knee_force_k_n, Unset):
            knee_force_k_n = UNSET
        else:
            knee_force_k_n = self.knee_force_k_n

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if femur_moment is not UNSET:
            field_dict["femur_moment"] = femur_moment
        if femur_moment_nm is not UNSET:
            field_dict["femur_moment_Nm"] = femur_moment_nm
        if hip_force is not UNSET:
            field_dict["hip_force"] = hip_force
        if hip_force_k_n is not UNSET:
            field_dict["hip_force_kN"] = hip_force_k_n
        if id is not UNSET:
            field_dict["id"] = id
        if impact_speed_m_s is not UNSET:
            field_dict["impact_speed_m_s"] = impact_speed_m_s
        if impactor_stiffness is not UNSET:
            field_dict["impactor_stiffness"] = impactor_stiffness
        if knee_force is not UNSET:
            field_dict["knee_force"] = knee_force
        if knee_force_k_n is not UNSET:
            field_dict["knee_force_kN"] = knee_force_k_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.file_source import FileSource  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_femur_moment(data: object) -> FileSource | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                femur_moment_type_1 = FileSource.from_dict(data)

                return femur_moment_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FileSource | None | Unset, data)

        femur_moment = _parse_femur_moment(d.pop("femur_moment", UNSET))

        def _parse_femur_moment_nm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        femur_moment_nm = _parse_femur_moment_nm(d.pop("femur_moment_Nm", UNSET))

        def _parse_hip_force(data: object) -> FileSource | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hip_force_type_1 = FileSource.from_dict(data)

                return hip_force_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FileSource | None | Unset, data)

        hip_force = _parse_hip_force(d.pop("hip_force", UNSET))

        def _parse_hip_force_k_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hip_force_k_n = _parse_hip_force_k_n(d.pop("hip_force_kN", UNSET))

        def _parse_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        id = _parse_id(d.pop("id", UNSET))

        def _parse_impact_speed_m_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        impact_speed_m_s = _parse_impact_speed_m_s(d.pop("impact_speed_m_s", UNSET))

        def _parse_impactor_stiffness(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        impactor_stiffness = _parse_impactor_stiffness(d.pop("impactor_stiffness", UNSET))

        def _parse_knee_force(data: object) -> FileSource | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                knee_force_type_1 = FileSource.from_dict(data)

                return knee_force_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FileSource | None | Unset, data)

        knee_force = _parse_knee_force(d.pop("knee_force", UNSET))

        def _parse_knee_force_k_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        knee_force_k_n = _parse_knee_force_k_n(d.pop("knee_force_kN", UNSET))

        risk_case = cls(
            femur_moment=femur_moment,
            femur_moment_nm=femur_moment_nm,
            hip_force=hip_force,
            hip_force_k_n=hip_force_k_n,
            id=id,
            impact_speed_m_s=impact_speed_m_s,
            impactor_stiffness=impactor_stiffness,
            knee_force=knee_force,
            knee_force_k_n=knee_force_k_n,
        )

        return risk_case
