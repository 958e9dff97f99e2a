from enum import StrEnum


class EmgManifestDtoChannelsAdditionalProperty(StrEnum):
    AL = "AL"
    BFLH = "BFLH"
    BFSH = "BFSH"
    FORCE = "force"
    GMAX = "GMAX"
    GMED = "GMED"
    LG = "LG"
    MG = "MG"
    RF = "RF"
    SOL = "SOL"
    TA = "TA"
    VL = "VL"
    VM = "VM"

    def __str__(self) -> str:
        return str(self.value)
