from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.group import Group
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.tuning_channel_muscle_activations import TuningChannelMuscleActivations


T = TypeVar("T", bound="TuningChannel")


@_attrs_define
class TuningChannel:
    """One EMG channel's comparison in the tuning.

    Attributes:
        at_max_level (bool): Whether the channel's muscle sits at the min/max level (within 1e-4 relative of beta).
        beta (float): The trial's min/max level (largest activation), dimensionless; may exceed 1.
        channel (str):  Example: RF.
        group (Group): Table 4-1's strength groups.
        measured_activation (float):
        model_activation (float):
        muscle_activations (TuningChannelMuscleActivations): Activation of each model muscle behind the channel,
            dimensionless.
        ratio (float): model_activation / measured_activation.
        trial (str): The test simulated (the channel's emg_max trial). Example: knee_extension.
        used (bool): Whether the ratio enters the group factor (false: the muscle is idle in its trial).
        trial_label (None | str | Unset): The study's own label of the trial (Appendix D), when given.
    """

    at_max_level: bool
    beta: float
    channel: str
    group: Group
    measured_activation: float
    model_activation: float
    muscle_activations: TuningChannelMuscleActivations
    ratio: float
    trial: str
    used: bool
    trial_label: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        at_max_level = self.at_max_level

        beta = self.beta

        channel = self.channel

        group = self.group.value

        measured_activation = self.measured_activation

        model_activation = self.model_activation

        muscle_activations = self.muscle_activations.to_dict()

        ratio = self.ratio

        trial = self.trial

        used = self.used

        trial_label: None | str | Unset
        if isinstance(self.trial_label, Unset):
            trial_label = UNSET
        else:
            trial_label = self.trial_label

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "at_max_level": at_max_level,
                "beta": beta,
                "channel": channel,
                "group": group,
                "measured_activation": measured_activation,
                "model_activation": model_activation,
                "muscle_activations": muscle_activations,
                "ratio": ratio,
                "trial": trial,
                "used": used,
            }
        )
        if trial_label is not UNSET:
            field_dict["trial_label"] = trial_label

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tuning_channel_muscle_activations import TuningChannelMuscleActivations  # noqa: PLC0415

        d = dict(src_dict)
        at_max_level = d.pop("at_max_level")

        beta = d.pop("beta")

        channel = d.pop("channel")

        group = Group(d.pop("group"))

        measured_activation = d.pop("measured_activation")

        model_activation = d.pop("model_activation")

        muscle_activations = TuningChannelMuscleActivations.from_dict(d.pop("muscle_activations"))

        ratio = d.pop("ratio")

        trial = d.pop("trial")

        used = d.pop("used")

        def _parse_trial_label(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        trial_label = _parse_trial_label(d.pop("trial_label", UNSET))

        tuning_channel = cls(
            at_max_level=at_max_level,
            beta=beta,
            channel=channel,
            group=group,
            measured_activation=measured_activation,
            model_activation=model_activation,
            muscle_activations=muscle_activations,
            ratio=ratio,
            trial=trial,
            used=used,
            trial_label=trial_label,
        )

        tuning_channel.additional_properties = d
        return tuning_channel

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
