from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="EmgMaxEntry")


@_attrs_define
class EmgMaxEntry:
    """A channel's maximum: the trial (a test name, or the Appendix D label) and the activation.

    Attributes:
        activation (float | None | Unset): Measured activation there: above 0 and at most 1 tunes the channel; another
            value
            is accepted and leaves the channel untuned, with a warning (as a missing entry does). Example: 1.0.
        test (None | str | Unset): Test name, e.g. knee_extension or one_foot_braking_max_90; takes precedence over
            `trial`. Example: knee_extension.
        trial (None | str | Unset): Appendix D's "Trial" label, e.g. "knee 90 Max. (one-foot)".
    """

    activation: float | None | Unset = UNSET
    test: None | str | Unset = UNSET
    trial: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        activation: float | None | Unset
        if isinstance(self.activation, Unset):
            activation = UNSET
        else:
            activation = self.activation

        test: None | str | Unset
        if isinstance(self.test, Unset):
            test = UNSET
        else:
            test = self.test

        trial: None | str | Unset
        if isinstance(self.trial, Unset):
            trial = UNSET
        else:
            trial = self.trial

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if activation is not UNSET:
            field_dict["activation"] = activation
        if test is not UNSET:
            field_dict["test"] = test
        if trial is not UNSET:
            field_dict["trial"] = trial

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_activation(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        activation = _parse_activation(d.pop("activation", UNSET))

        def _parse_test(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        test = _parse_test(d.pop("test", UNSET))

        def _parse_trial(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        trial = _parse_trial(d.pop("trial", UNSET))

        emg_max_entry = cls(
            activation=activation,
            test=test,
            trial=trial,
        )

        return emg_max_entry
