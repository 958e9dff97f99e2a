from enum import StrEnum


class Field(StrEnum):
    EMG = "emg"
    JOINT_MOMENTS_NM = "joint_moments_Nm"
    JOINT_REACTIONS_N = "joint_reactions_N"
    MAX_ACTIVATION = "max_activation"
    MUSCLES_ACTIVATION = "muscles.activation"
    MUSCLES_FORCE_N = "muscles.force_N"
    MUSCLES_NAME = "muscles.name"
    MUSCLES_SIDE = "muscles.side"
    SEAT_REACTIONS_N = "seat_reactions_N"
    SOLVER = "solver"
    SUPPORTS_NM = "supports_Nm"
    WITHIN_STRENGTH = "within_strength"

    def __str__(self) -> str:
        return str(self.value)
