from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.side import Side
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_posture import ModelPosture
    from ..models.seed_posture import SeedPosture
    from ..models.segment_lengths import SegmentLengths
    from ..models.segments_cm import SegmentsCm


T = TypeVar("T", bound="MomentArmRequest")


@_attrs_define
class MomentArmRequest:
    """Muscle lengths and moment arms of one leg at one or more postures,
    optionally on the model scaled to the segment lengths.

        Attributes:
            postures (list[ModelPosture | SeedPosture]):
            side (Side): A leg.
            segment_lengths (None | SegmentLengths | SegmentsCm | Unset):
    """

    postures: list[ModelPosture | SeedPosture]
    side: Side
    segment_lengths: None | SegmentLengths | SegmentsCm | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.model_posture import ModelPosture  # noqa: PLC0415
        from ..models.segment_lengths import SegmentLengths  # noqa: PLC0415
        from ..models.segments_cm import SegmentsCm  # noqa: PLC0415

        postures = []
        for postures_item_data in self.postures:
            postures_item: dict[str, Any]
            if isinstance(postures_item_data, ModelPosture):
                postures_item = postures_item_data.to_dict()
            else:
                postures_item = postures_item_data.to_dict()

            postures.append(postures_item)

        side = self.side.value

        segment_lengths: dict[str, Any] | None | Unset
        if isinstance(self.segment_lengths, Unset):
            segment_lengths = UNSET
        elif isinstance(self.segment_lengths, SegmentLengths):
            segment_lengths = self.segment_lengths.to_dict()
        elif isinstance(self.segment_lengths, SegmentsCm):
            segment_lengths = self.segment_lengths.to_dict()
        else:
            segment_lengths = self.segment_lengths

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "postures": postures,
                "side": side,
            }
        )
        if segment_lengths is not UNSET:
            field_dict["segment_lengths"] = segment_lengths

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_posture import ModelPosture  # noqa: PLC0415
        from ..models.seed_posture import SeedPosture  # noqa: PLC0415
        from ..models.segment_lengths import SegmentLengths  # noqa: PLC0415
        from ..models.segments_cm import SegmentsCm  # noqa: PLC0415

        d = dict(src_dict)
        postures = []
        _postures = d.pop("postures")
        for postures_item_data in _postures:

            def _parse_postures_item(data: object) -> ModelPosture | SeedPosture:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_posture_item_type_0 = ModelPosture.from_dict(data)

                    return componentsschemas_posture_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_posture_item_type_1 = SeedPosture.from_dict(data)

                return componentsschemas_posture_item_type_1

            postures_item = _parse_postures_item(postures_item_data)

            postures.append(postures_item)

        side = Side(d.pop("side"))

        def _parse_segment_lengths(data: object) -> None | SegmentLengths | SegmentsCm | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_segment_lengths_input_type_0 = SegmentLengths.from_dict(data)

                return componentsschemas_segment_lengths_input_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_segment_lengths_input_type_1 = SegmentsCm.from_dict(data)

                return componentsschemas_segment_lengths_input_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SegmentLengths | SegmentsCm | Unset, data)

        segment_lengths = _parse_segment_lengths(d.pop("segment_lengths", UNSET))

        moment_arm_request = cls(
            postures=postures,
            side=side,
            segment_lengths=segment_lengths,
        )

        return moment_arm_request
