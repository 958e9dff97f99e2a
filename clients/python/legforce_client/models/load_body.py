from enum import StrEnum


class LoadBody(StrEnum):
    CALCN = "calcn"
    FEMUR = "femur"
    TALUS = "talus"
    TIBIA = "tibia"
    TOES = "toes"

    def __str__(self) -> str:
        return str(self.value)
