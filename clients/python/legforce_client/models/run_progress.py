from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="RunProgress")


@_attrs_define
class RunProgress:
    """
    Attributes:
        done (int):
        failed (int):
        held (int): Held back, not tuned (an earlier failure on unchanged data); counted in total and done.
        skipped (int): Already up to date when their turn came (another run tuned them).
        succeeded (int):
        total (int):
    """

    done: int
    failed: int
    held: int
    skipped: int
    succeeded: int
    total: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        done = self.done

        failed = self.failed

        held = self.held

        skipped = self.skipped

        succeeded = self.succeeded

        total = self.total

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "done": done,
                "failed": failed,
                "held": held,
                "skipped": skipped,
                "succeeded": succeeded,
                "total": total,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        done = d.pop("done")

        failed = d.pop("failed")

        held = d.pop("held")

        skipped = d.pop("skipped")

        succeeded = d.pop("succeeded")

        total = d.pop("total")

        run_progress = cls(
            done=done,
            failed=failed,
            held=held,
            skipped=skipped,
            succeeded=succeeded,
            total=total,
        )

        run_progress.additional_properties = d
        return run_progress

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
