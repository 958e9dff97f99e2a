from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.side import Side
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_posture import ModelPosture
    from ..models.segment_lengths import SegmentLengths


T = TypeVar("T", bound="LegGeometryRequest")


@_attrs_define
class LegGeometryRequest:
    """A leg at a posture, on the model scaled to the segment lengths when given (a
    prediction's `subject.segment_lengths_m` and `model_posture_deg.<side>` draw what it solved).

        Attributes:
            posture_deg (ModelPosture): A leg's six coordinates in OpenSim's convention, degrees: hip flexion positive,
                adduction positive, knee_angle negative in flexion (0 straight), ankle_angle
                positive in dorsiflexion. Each within the model's range (GET /v1/model).
            side (Side): A leg.
            segment_lengths_m (None | SegmentLengths | Unset):
    """

    posture_deg: ModelPosture
    side: Side
    segment_lengths_m: None | SegmentLengths | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.segment_lengths import SegmentLengths  # noqa: PLC0415

        posture_deg = self.posture_deg.to_dict()

        side = self.side.value

        segment_lengths_m: dict[str, Any] | None | Unset
        if isinstance(self.segment_lengths_m, Unset):
            segment_lengths_m = UNSET
        elif isinstance(self.segment_lengths_m, SegmentLengths):
            segment_lengths_m = self.segment_lengths_m.to_dict()
        else:
            segment_lengths_m = self.segment_lengths_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "posture_deg": posture_deg,
                "side": side,
            }
        )
        if segment_lengths_m is not UNSET:
            field_dict["segment_lengths_m"] = segment_lengths_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_posture import ModelPosture  # noqa: PLC0415
        from ..models.segment_lengths import SegmentLengths  # noqa: PLC0415

        d = dict(src_dict)
        posture_deg = ModelPosture.from_dict(d.pop("posture_deg"))

        side = Side(d.pop("side"))

        def _parse_segment_lengths_m(data: object) -> None | SegmentLengths | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                segment_lengths_m_type_1 = SegmentLengths.from_dict(data)

                return segment_lengths_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SegmentLengths | Unset, data)

        segment_lengths_m = _parse_segment_lengths_m(d.pop("segment_lengths_m", UNSET))

        leg_geometry_request = cls(
            posture_deg=posture_deg,
            side=side,
            segment_lengths_m=segment_lengths_m,
        )

        return leg_geometry_request
