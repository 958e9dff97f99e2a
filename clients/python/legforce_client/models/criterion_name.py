from enum import StrEnum


class CriterionName(StrEnum):
    MINMAX = "minmax"
    MINMAX_LEXICOGRAPHIC = "minmax_lexicographic"
    POLYNOMIAL = "polynomial"

    def __str__(self) -> str:
        return str(self.value)
