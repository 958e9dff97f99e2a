from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.emg_use import EmgUse
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.emg_session_used import EmgSessionUsed
    from ..models.per_side_emg_leg import PerSideEmgLeg


T = TypeVar("T", bound="EmgUsed")


@_attrs_define
class EmgUsed:
    """The measured activations' use in a prediction.

    Attributes:
        emg_use (EmgUse): How measured activations (`emg`) enter the recruitment (docs/recruitment.md):
            `antagonist_lower_bounds`: the channels whose muscles oppose the leg's demand
            (negative alignment of their moments with it) bound their muscles' activations
            from below; `lower_bounds`: every channel given does; `track`: a second-order
            cone stage after min/max draws the given channels' muscles towards their
            measurements (least Euclidean distance) in equilibrium, the min/max level
            allowed to rise by at most 5 % (min/max criterion only). Bounds that leave no
            solution within strength are lowered by the least total amount, and the
            response says which and by how much.
        legs (PerSideEmgLeg): A value per leg; a leg not solved is left out.
        session (EmgSessionUsed | None | Unset):
    """

    emg_use: EmgUse
    legs: PerSideEmgLeg
    session: EmgSessionUsed | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.emg_session_used import EmgSessionUsed  # noqa: PLC0415

        emg_use = self.emg_use.value

        legs = self.legs.to_dict()

        session: dict[str, Any] | None | Unset
        if isinstance(self.session, Unset):
            session = UNSET
        elif isinstance(self.session, EmgSessionUsed):
            session = self.session.to_dict()
        else:
            session = self.session

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "emg_use": emg_use,
                "legs": legs,
            }
        )
        if session is not UNSET:
            field_dict["session"] = session

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_session_used import EmgSessionUsed  # noqa: PLC0415
        from ..models.per_side_emg_leg import PerSideEmgLeg  # noqa: PLC0415

        d = dict(src_dict)
        emg_use = EmgUse(d.pop("emg_use"))

        legs = PerSideEmgLeg.from_dict(d.pop("legs"))

        def _parse_session(data: object) -> EmgSessionUsed | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                session_type_1 = EmgSessionUsed.from_dict(data)

                return session_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EmgSessionUsed | None | Unset, data)

        session = _parse_session(d.pop("session", UNSET))

        emg_used = cls(
            emg_use=emg_use,
            legs=legs,
            session=session,
        )

        emg_used.additional_properties = d
        return emg_used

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
