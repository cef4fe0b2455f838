"""The English template pack ``en``: the wording of every cemrs explanation."""
