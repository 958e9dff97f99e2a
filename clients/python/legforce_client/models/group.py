from enum import StrEnum


class Group(StrEnum):
    HIP_ABDUCTORS = "hip_abductors"
    HIP_ADDUCTORS = "hip_adductors"
    KNEE_EXTENSORS = "knee_extensors"
    KNEE_FLEXORS = "knee_flexors"

    def __str__(self) -> str:
        return str(self.value)
