from enum import StrEnum


class SeatModel(StrEnum):
    NONE = "none"
    THIGH = "thigh"

    def __str__(self) -> str:
        return str(self.value)
