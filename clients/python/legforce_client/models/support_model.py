from enum import StrEnum


class SupportModel(StrEnum):
    CARTESIAN = "cartesian"

    def __str__(self) -> str:
        return str(self.value)
