from enum import StrEnum


class ProfileSelectorType0(StrEnum):
    CURRENT = "current"

    def __str__(self) -> str:
        return str(self.value)
