from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.group_factors import GroupFactors
    from ..models.strength_muscles import StrengthMuscles


T = TypeVar("T", bound="Strength")


@_attrs_define
class Strength:
    """Strength scaling of Table A1: group factors, then per-muscle factors on top.
    Absent: Table A1 as printed (every factor 1). Which factors belong with this
    model: the ones `legforce tune` or the service's strength tuning gives for the
    subject (docs/requests.md); the study's Table 4-2 factors were tuned on AnyBody.

        Attributes:
            groups (GroupFactors | None | Unset):
            muscles (StrengthMuscles | Unset): Per Table A1 muscle: a strength factor, above 0, at most 10.
    """

    groups: GroupFactors | None | Unset = UNSET
    muscles: StrengthMuscles | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.group_factors import GroupFactors  # noqa: PLC0415

        groups: dict[str, Any] | None | Unset
        if isinstance(self.groups, Unset):
            groups = UNSET
        elif isinstance(self.groups, GroupFactors):
            groups = self.groups.to_dict()
        else:
            groups = self.groups

        muscles: dict[str, Any] | Unset = UNSET
        if not isinstance(self.muscles, Unset):
            muscles = self.muscles.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if groups is not UNSET:
            field_dict["groups"] = groups
        if muscles is not UNSET:
            field_dict["muscles"] = muscles

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.group_factors import GroupFactors  # noqa: PLC0415
        from ..models.strength_muscles import StrengthMuscles  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_groups(data: object) -> GroupFactors | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                groups_type_1 = GroupFactors.from_dict(data)

                return groups_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GroupFactors | None | Unset, data)

        groups = _parse_groups(d.pop("groups", UNSET))

        _muscles = d.pop("muscles", UNSET)
        muscles: StrengthMuscles | Unset
        if isinstance(_muscles, Unset):
            muscles = UNSET
        else:
            muscles = StrengthMuscles.from_dict(_muscles)

        strength = cls(
            groups=groups,
            muscles=muscles,
        )

        return strength
