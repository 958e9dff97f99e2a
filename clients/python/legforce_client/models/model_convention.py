from enum import StrEnum


class ModelConvention(StrEnum):
    MODEL = "model"

    def __str__(self) -> str:
        return str(self.value)
