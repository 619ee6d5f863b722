method fhdof
