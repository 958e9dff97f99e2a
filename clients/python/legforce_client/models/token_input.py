from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TokenInput")


@_attrs_define
class TokenInput:
    """A token to create (admin). The token itself is in the reply, once.

    Attributes:
        scope (str): What the token may do: `read` < `write` < `admin`, each including the ones before. Example: read.
        expires_in (None | str | Unset): Lifetime: a whole number and a unit `s`, `m`, `h`, `d` or `w` (e.g. `30d`,
            `12h`), at most
            ten years; absent or null: the token never expires. Past it the token is refused (401). Example: 30d.
        label (None | str | Unset): A note kept with the token (who or what it is for), at most 200 bytes.
    """

    scope: str
    expires_in: None | str | Unset = UNSET
    label: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        scope = self.scope

        expires_in: None | str | Unset
        if isinstance(self.expires_in, Unset):
            expires_in = UNSET
        else:
            expires_in = self.expires_in

        label: None | str | Unset
        if isinstance(self.label, Unset):
            label = UNSET
        else:
            label = self.label

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "scope": scope,
            }
        )
        if expires_in is not UNSET:
            field_dict["expires_in"] = expires_in
        if label is not UNSET:
            field_dict["label"] = label

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        scope = d.pop("scope")

        def _parse_expires_in(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        expires_in = _parse_expires_in(d.pop("expires_in", UNSET))

        def _parse_label(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        label = _parse_label(d.pop("label", UNSET))

        token_input = cls(
            scope=scope,
            expires_in=expires_in,
            label=label,
        )

        return token_input
