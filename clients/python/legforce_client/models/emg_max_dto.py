from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="EmgMaxDto")


@_attrs_define
class EmgMaxDto:
    """Where a channel's maximum EMG was recorded, and the measured activation there (0..1].

    Attributes:
        activation (float):  Example: 1.0.
        test (str): A test name: an MVC test or a condition. Example: knee_extension.
    """

    activation: float
    test: str

    def to_dict(self) -> dict[str, Any]:
        activation = self.activation

        test = self.test

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "activation": activation,
                "test": test,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        activation = d.pop("activation")

        test = d.pop("test")

        emg_max_dto = cls(
            activation=activation,
            test=test,
        )

        return emg_max_dto
