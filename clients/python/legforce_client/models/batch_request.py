from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.field import Field
from ..types import UNSET, Unset

T = TypeVar("T", bound="BatchRequest")


@_attrs_define
class BatchRequest:
    """
    Attributes:
        requests (list[Any]): Up to 1000 prediction requests (see PredictionRequest). Each item is validated
            on its own: an invalid item, of any JSON type, gets its own 422 result.
        fields (list[Field] | None | Unset): Only these parts of each prediction (e.g. `["max_activation",
            "muscles.force_N"]`):
            each 200 result's body is then a PredictionFields, not a whole Prediction. For
            oracle callers; absent: whole predictions.
    """

    requests: list[Any]
    fields: list[Field] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        requests = self.requests

        fields: list[str] | None | Unset
        if isinstance(self.fields, Unset):
            fields = UNSET
        elif isinstance(self.fields, list):
            fields = []
            for fields_type_0_item_data in self.fields:
                fields_type_0_item = fields_type_0_item_data.value
                fields.append(fields_type_0_item)

        else:
            fields = self.fields

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "requests": requests,
            }
        )
        if fields is not UNSET:
            field_dict["fields"] = fields

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        requests = cast(list[Any], d.pop("requests"))

        def _parse_fields(data: object) -> list[Field] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                fields_type_0 = []
                _fields_type_0 = data
                for fields_type_0_item_data in _fields_type_0:
                    fields_type_0_item = Field(fields_type_0_item_data)

                    fields_type_0.append(fields_type_0_item)

                return fields_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Field] | None | Unset, data)

        fields = _parse_fields(d.pop("fields", UNSET))

        batch_request = cls(
            requests=requests,
            fields=fields,
        )

        return batch_request
