from enum import StrEnum


class EmgUse(StrEnum):
    ANTAGONIST_LOWER_BOUNDS = "antagonist_lower_bounds"
    LOWER_BOUNDS = "lower_bounds"
    TRACK = "track"

    def __str__(self) -> str:
        return str(self.value)
