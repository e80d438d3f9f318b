// placeholder: the engine lands here
