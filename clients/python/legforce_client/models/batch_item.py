from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.prediction import Prediction
    from ..models.prediction_fields import PredictionFields
    from ..models.problem import Problem


T = TypeVar("T", bound="BatchItem")


@_attrs_define
class BatchItem:
    """One batch item: the status and body the single-request endpoint would answer.

    Attributes:
        body (Prediction | PredictionFields | Problem): A Prediction (status 200) or a Problem (any other status).
        status (int):
    """

    body: Prediction | PredictionFields | Problem
    status: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.prediction import Prediction  # noqa: PLC0415
        from ..models.problem import Problem  # noqa: PLC0415

        body: dict[str, Any]
        if isinstance(self.body, Prediction):
            body = self.body.to_dict()
        elif isinstance(self.body, Problem):
            body = self.body.to_dict()
        else:
            body = self.body.to_dict()

        status = self.status

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "body": body,
                "status": status,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.prediction import Prediction  # noqa: PLC0415
        from ..models.prediction_fields import PredictionFields  # noqa: PLC0415
        from ..models.problem import Problem  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_body(data: object) -> Prediction | PredictionFields | Problem:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_batch_body_type_0 = Prediction.from_dict(data)

                return componentsschemas_batch_body_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_batch_body_type_1 = Problem.from_dict(data)

                return componentsschemas_batch_body_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_batch_body_type_2 = PredictionFields.from_dict(data)

            return componentsschemas_batch_body_type_2

        body = _parse_body(d.pop("body"))

        status = d.pop("status")

        batch_item = cls(
            body=body,
            status=status,
        )

        batch_item.additional_properties = d
        return batch_item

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
