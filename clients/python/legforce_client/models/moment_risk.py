from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.peak_from import PeakFrom


T = TypeVar("T", bound="MomentRisk")


@_attrs_define
class MomentRisk:
    """A moment-based risk and the moment it was read at.

    Attributes:
        input_nm (float):
        risk (float): Probability, 0 to 1.
        peak (None | PeakFrom | Unset):
    """

    input_nm: float
    risk: float
    peak: None | PeakFrom | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.peak_from import PeakFrom  # noqa: PLC0415

        input_nm = self.input_nm

        risk = self.risk

        peak: dict[str, Any] | None | Unset
        if isinstance(self.peak, Unset):
            peak = UNSET
        elif isinstance(self.peak, PeakFrom):
            peak = self.peak.to_dict()
        else:
            peak = self.peak

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "input_Nm": input_nm,
                "risk": risk,
            }
        )
        if peak is not UNSET:
            field_dict["peak"] = peak

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.peak_from import PeakFrom  # noqa: PLC0415

        d = dict(src_dict)
        input_nm = d.pop("input_Nm")

        risk = d.pop("risk")

        def _parse_peak(data: object) -> None | PeakFrom | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                peak_type_1 = PeakFrom.from_dict(data)

                return peak_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PeakFrom | Unset, data)

        peak = _parse_peak(d.pop("peak", UNSET))

        moment_risk = cls(
            input_nm=input_nm,
            risk=risk,
            peak=peak,
        )

        moment_risk.additional_properties = d
        return moment_risk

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
