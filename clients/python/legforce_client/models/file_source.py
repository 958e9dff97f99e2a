from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.file_units import FileUnits


T = TypeVar("T", bound="FileSource")


@_attrs_define
class FileSource:
    """A peak to read from what an FE run gives back (read by `legforce injury-risk --input`,
    relative to the request file's directory; `POST /v1/injury-risk` refuses it).

        Attributes:
            file (str): Path of the file, relative to the request file's directory. Example: rcforc.
            units (FileUnits): The units of the file's values, declared (nothing is guessed).
            component (None | str | Unset): `rcforc`/`secforc`: the value whose peak is taken: `mag` (default, the
                resultant), `x`,
                `y`, `z`, or a resultant in a plane `xy`, `yz`, `zx` (e.g. the two bending components).
            format_ (None | str | Unset): `rcforc` (LS-DYNA contact resultants), `secforc` (LS-DYNA cross-section forces and
                moments) or `curve` (two columns `time, value`); default from the file name: a name
                starting `rcforc` or `secforc` is that, anything else a curve.
            interface (int | None | Unset): `rcforc` only (required there): the contact interface id.
            section (int | None | Unset): `secforc` only (required there): the cross-section id.
            side (None | str | Unset): `rcforc` only: `master` (default) or `slave`.
    """

    file: str
    units: FileUnits
    component: None | str | Unset = UNSET
    format_: None | str | Unset = UNSET
    interface: int | None | Unset = UNSET
    section: int | None | Unset = UNSET
    side: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        file = self.file

        units = self.units.to_dict()

        component: None | str | Unset
        if isinstance(self.component, Unset):
            component = UNSET
        else:
            component = self.component

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        else:
            format_ = self.format_

        interface: int | None | Unset
        if isinstance(self.interface, Unset):
            interface = UNSET
        else:
            interface = self.interface

        section: int | None | Unset
        if isinstance(self.section, Unset):
            section = UNSET
        else:
            section = self.section

        side: None | str | Unset
        if isinstance(self.side, Unset):
            side = UNSET
        else:
            side = self.side

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "file": file,
                "units": units,
            }
        )
        if component is not UNSET:
            field_dict["component"] = component
        if format_ is not UNSET:
            field_dict["format"] = format_
        if interface is not UNSET:
            field_dict["interface"] = interface
        if section is not UNSET:
            field_dict["section"] = section
        if side is not UNSET:
            field_dict["side"] = side

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.file_units import FileUnits  # noqa: PLC0415

        d = dict(src_dict)
        file = d.pop("file")

        units = FileUnits.from_dict(d.pop("units"))

        def _parse_component(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        component = _parse_component(d.pop("component", UNSET))

        def _parse_format_(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        format_ = _parse_format_(d.pop("format", UNSET))

        def _parse_interface(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        interface = _parse_interface(d.pop("interface", UNSET))

        def _parse_section(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        section = _parse_section(d.pop("section", UNSET))

        def _parse_side(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        side = _parse_side(d.pop("side", UNSET))

        file_source = cls(
            file=file,
            units=units,
            component=component,
            format_=format_,
            interface=interface,
            section=section,
            side=side,
        )

        return file_source
