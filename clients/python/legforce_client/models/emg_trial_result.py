from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.emg_trial_result_activation import EmgTrialResultActivation


T = TypeVar("T", bound="EmgTrialResult")


@_attrs_define
class EmgTrialResult:
    """One test of a processed EMG session: repetitions averaged, activations normalized.

    Attributes:
        activation (EmgTrialResultActivation): Per EMG channel: the window mean of its envelope over the channel's
            session maximum, 0..1.
        force_n (float): Hold-window mean force (absolute), N, averaged over the repetitions.
        repetitions (int):
        test (str):  Example: knee_extension.
    """

    activation: EmgTrialResultActivation
    force_n: float
    repetitions: int
    test: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        activation = self.activation.to_dict()

        force_n = self.force_n

        repetitions = self.repetitions

        test = self.test

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "activation": activation,
                "force_N": force_n,
                "repetitions": repetitions,
                "test": test,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.emg_trial_result_activation import EmgTrialResultActivation  # noqa: PLC0415

        d = dict(src_dict)
        activation = EmgTrialResultActivation.from_dict(d.pop("activation"))

        force_n = d.pop("force_N")

        repetitions = d.pop("repetitions")

        test = d.pop("test")

        emg_trial_result = cls(
            activation=activation,
            force_n=force_n,
            repetitions=repetitions,
            test=test,
        )

        emg_trial_result.additional_properties = d
        return emg_trial_result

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
