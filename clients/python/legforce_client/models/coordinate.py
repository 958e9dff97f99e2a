from enum import StrEnum


class Coordinate(StrEnum):
    ANKLE_ANGLE = "ankle_angle"
    HIP_ADDUCTION = "hip_adduction"
    HIP_FLEXION = "hip_flexion"
    HIP_ROTATION = "hip_rotation"
    KNEE_ANGLE = "knee_angle"
    SUBTALAR_ANGLE = "subtalar_angle"

    def __str__(self) -> str:
        return str(self.value)
