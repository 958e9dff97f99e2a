from enum import StrEnum


class Task(StrEnum):
    ONE_FOOT_BRAKING = "one_foot_braking"
    TWO_FOOT_BRACING = "two_foot_bracing"

    def __str__(self) -> str:
        return str(self.value)
