from enum import StrEnum


class SeedConvention(StrEnum):
    SEED = "seed"

    def __str__(self) -> str:
        return str(self.value)
