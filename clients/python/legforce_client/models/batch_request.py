from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="BatchRequest")


@_attrs_define
class BatchRequest:
    """
    Attributes:
        requests (list[Any]): Up to 1000 prediction requests (see PredictionRequest). Each item is validated
            on its own: an invalid item, of any JSON type, gets its own 422 result.
    """

    requests: list[Any]

    def to_dict(self) -> dict[str, Any]:
        requests = self.requests

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "requests": requests,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        requests = cast(list[Any], d.pop("requests"))

        batch_request = cls(
            requests=requests,
        )

        return batch_request
