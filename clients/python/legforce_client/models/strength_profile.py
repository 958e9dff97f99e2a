from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.tuned_group_factors import TunedGroupFactors
    from ..models.tuning_result import TuningResult


T = TypeVar("T", bound="StrengthProfile")


@_attrs_define
class StrengthProfile:
    """A stored strength profile version.

    Attributes:
        basis_session_id (int): The subject's newest session when computed; a newer session makes the profile stale.
        created_at (str):
        group_factors (TunedGroupFactors): The four strength factors a tuning gives, per Table 4-1 group: each
            multiplies the group's Table A1 strengths.
        id (int):
        session_ids (list[int]): The sessions whose data the tuning used.
        subject_id (int):
        tuning (TuningResult): A tuning's answer: what `legforce tune` prints and the service stores with a profile.
        version (int): 1, 2, ... per subject; a new tuning adds a version, none is overwritten.
        tuning_run_id (int | None | Unset): The tuning run that computed it (null: POST strength-tuning).
    """

    basis_session_id: int
    created_at: str
    group_factors: TunedGroupFactors
    id: int
    session_ids: list[int]
    subject_id: int
    tuning: TuningResult
    version: int
    tuning_run_id: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        basis_session_id = self.basis_session_id

        created_at = self.created_at

        group_factors = self.group_factors.to_dict()

        id = self.id

        session_ids = self.session_ids

        subject_id = self.subject_id

        tuning = self.tuning.to_dict()

        version = self.version

        tuning_run_id: int | None | Unset
        if isinstance(self.tuning_run_id, Unset):
            tuning_run_id = UNSET
        else:
            tuning_run_id = self.tuning_run_id

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "basis_session_id": basis_session_id,
                "created_at": created_at,
                "group_factors": group_factors,
                "id": id,
                "session_ids": session_ids,
                "subject_id": subject_id,
                "tuning": tuning,
                "version": version,
            }
        )
        if tuning_run_id is not UNSET:
            field_dict["tuning_run_id"] = tuning_run_id

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tuned_group_factors import TunedGroupFactors  # noqa: PLC0415
        from ..models.tuning_result import TuningResult  # noqa: PLC0415

        d = dict(src_dict)
        basis_session_id = d.pop("basis_session_id")

        created_at = d.pop("created_at")

        group_factors = TunedGroupFactors.from_dict(d.pop("group_factors"))

        id = d.pop("id")

        session_ids = cast(list[int], d.pop("session_ids"))

        subject_id = d.pop("subject_id")

        tuning = TuningResult.from_dict(d.pop("tuning"))

        version = d.pop("version")

        def _parse_tuning_run_id(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        tuning_run_id = _parse_tuning_run_id(d.pop("tuning_run_id", UNSET))

        strength_profile = cls(
            basis_session_id=basis_session_id,
            created_at=created_at,
            group_factors=group_factors,
            id=id,
            session_ids=session_ids,
            subject_id=subject_id,
            tuning=tuning,
            version=version,
            tuning_run_id=tuning_run_id,
        )

        strength_profile.additional_properties = d
        return strength_profile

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
